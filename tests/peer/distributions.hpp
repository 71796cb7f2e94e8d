// Next-token distributions compared: what the peer tests hold our logits to llama.cpp's by.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace saycan::lm::test {

inline std::vector<double> log_softmax(std::span<const float> logits) {
  const float top = *std::max_element(logits.begin(), logits.end());
  double sum = 0.0;
  for (const float x : logits) sum += std::exp(static_cast<double>(x) - top);
  const double log_sum = std::log(sum);
  std::vector<double> out(logits.size());
  for (std::size_t v = 0; v < logits.size(); ++v) out[v] = logits[v] - top - log_sum;
  return out;
}

// KL(llama.cpp || ours) of one position's next-token distributions.
inline double kl_divergence(std::span<const float> peer, std::span<const float> ours) {
  const auto p = log_softmax(peer);
  const auto q = log_softmax(ours);
  double kl = 0.0;
  for (std::size_t v = 0; v < p.size(); ++v) kl += std::exp(p[v]) * (p[v] - q[v]);
  return kl;
}

}  // namespace saycan::lm::test
