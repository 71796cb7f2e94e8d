#include "planner/request_context.hpp"

#include <cmath>
#include <string>

namespace saycan::planner {

std::vector<float> request_context(const lm::LanguageModel& model, std::string_view request) {
  const std::size_t d = model.config().n_embd;
  std::vector<float> mean(d, 0.0f), row(d);
  std::string text(1, ' ');
  text.append(request);
  const auto tokens = model.tokenizer().encode_continuation(text);
  for (lm::Token t : tokens) {
    model.transformer().weights().token_embd.row(static_cast<std::size_t>(t), row.data());
    for (std::size_t i = 0; i < d; ++i) mean[i] += row[i];
  }
  double squares = 0.0;
  for (float x : mean) squares += static_cast<double>(x) * x;
  const double rms = std::sqrt(squares / static_cast<double>(d));
  if (rms > 0.0) {
    for (float& x : mean) x = static_cast<float>(x / rms);
  }
  return mean;
}

}  // namespace saycan::planner
