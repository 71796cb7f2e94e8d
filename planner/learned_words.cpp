#include "planner/learned_words.hpp"

#include "sim/binary_io.hpp"
#include "sim/regular_file.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace saycan::planner {
namespace {

using json = nlohmann::json;

std::string hex(std::uint64_t v) {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(v));
  return out;
}

}  // namespace

std::uint64_t model_digest(const lm::LanguageModel& model) {
  const auto bytes = model.transformer().file().bytes();
  return sim::fnv1a64({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
}

std::filesystem::path words_file(const std::filesystem::path& dir, const std::filesystem::path& model_file) {
  return dir / (model_file.stem().string() + ".words");
}

void save_words(const std::filesystem::path& file, const lm::LanguageModel& model, const lm::OutputRows& rows,
                const std::vector<std::string>& skills) {
  // {"token", "text", "row"} for each token of `tokens`, its row of `d` floats from `values`.
  const auto listed = [&](std::span<const lm::Token> tokens, std::span<const float> values, std::size_t d) {
    json out = json::array();
    for (std::size_t j = 0; j < tokens.size(); ++j) {
      out.push_back({{"token", tokens[j]},
                     {"text", model.tokenizer().vocabulary().text(tokens[j])},
                     {"row", std::vector<float>(values.begin() + static_cast<std::ptrdiff_t>(j * d),
                                                values.begin() + static_cast<std::ptrdiff_t>((j + 1) * d))}});
    }
    return out;
  };
  const json doc = {{"format", kWordsFormat},
                    {"model", std::filesystem::path(model.transformer().file().source()).filename().string()},
                    {"model_digest", hex(model_digest(model))},
                    {"n_embd", rows.n_embd()},
                    {"context_width", rows.context_width()},
                    {"skills", skills},
                    {"words", listed(rows.tokens(), rows.rows(), rows.width())},
                    {"shifts", listed(rows.shifted(), rows.shifts(), rows.context_width())}};
  const std::string text = doc.dump() + "\n";
  try {
    sim::write_file_atomically(file, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
  } catch (const std::runtime_error& e) {
    throw WordsFileError(file.string() + ": " + e.what());
  }
}

WordsModel words_model(const lm::LanguageModel& model) { return {hex(model_digest(model)), model.config().n_embd}; }

LearnedWords load_words(const std::filesystem::path& file, const lm::LanguageModel& model) {
  return load_words(file, words_model(model));
}

LearnedWords load_words(const std::filesystem::path& file, const WordsModel& model) {
  std::string text;
  try {
    text = sim::read_regular_file(file, kWordsFileBytes, "a words file");
  } catch (const sim::FileReadError& e) {
    throw WordsFileError(e.what());
  }
  return parse_words(text, file.string(), model);
}

}  // namespace saycan::planner
