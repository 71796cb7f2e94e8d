#include "planner/learned_words.hpp"

#include "sim/binary_io.hpp"
#include "lm/lm_error.hpp"
#include "sim/json_reader.hpp"
#include "sim/regular_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace saycan::planner {
namespace {

using json = nlohmann::json;
constexpr const char* kFormat = "saycan words 1";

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
      out.push_back({{"token", tokens[j]}, {"text", model.tokenizer().vocabulary().text(tokens[j])},
                     {"row", std::vector<float>(values.begin() + static_cast<std::ptrdiff_t>(j * d),
                                                values.begin() + static_cast<std::ptrdiff_t>((j + 1) * d))}});
    }
    return out;
  };
  const json doc = {{"format", kFormat},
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

LearnedWords load_words(const std::filesystem::path& file, const lm::LanguageModel& model) {
  const auto fail = [&](const std::string& what) { return WordsFileError(file.string() + ": " + what); };
  std::string text;
  try {
    text = sim::read_regular_file(file, kWordsFileBytes, "a words file");
  } catch (const sim::FileReadError& e) {
    throw WordsFileError(e.what());
  }
  const json doc = sim::try_parse_json(text).value_or(json::value_t::discarded);
  if (doc.is_discarded() || !doc.is_object()) throw fail("not JSON");
  if (doc.value("format", "") != kFormat) throw fail(std::string("not a words file (expected \"format\": \"") + kFormat + "\")");
  const std::string digest = hex(model_digest(model));
  if (doc.value("model_digest", "") != digest) {
    throw fail("was learned for another model (" + doc.value("model", std::string("?")) + ", digest " + doc.value("model_digest", std::string("?")) +
               ", not " + digest + "): run saycan learn-skill again for this one");
  }
  const auto context = doc.value("context_width", std::size_t{0});
  if (context > kWordsContextWidth) throw fail("a context of " + std::to_string(context) + " floats, more than the limit of " + std::to_string(kWordsContextWidth));
  const std::size_t d = model.config().n_embd + context;
  if (!doc.contains("words")) throw fail("no \"words\" array");
  std::vector<float> rows, shifts;
  // The tokens and rows of `key`, each row of `width` floats.
  const auto read = [&](const char* key, std::size_t width, std::vector<float>& values) {
    std::vector<lm::Token> tokens;
    if (!doc.contains(key)) return tokens;
    if (!doc[key].is_array()) throw fail(std::string("\"") + key + "\" must be an array");
    for (const json& w : doc[key]) {
      if (!w.is_object() || !w.contains("token") || !w["token"].is_number_integer() || !w.contains("row") || !w["row"].is_array() ||
          w["row"].size() != width) {
        throw fail(std::string("each of \"") + key + "\" needs an integer \"token\" and a \"row\" of " + std::to_string(width) + " numbers");
      }
      tokens.push_back(w["token"].get<lm::Token>());
      for (const json& x : w["row"]) {
        if (!x.is_number() || !std::isfinite(x.get<double>())) throw fail("a row holds a value that is not a finite number");
        values.push_back(x.get<float>());
      }
    }
    return tokens;
  };
  std::vector<lm::Token> tokens = read("words", d, rows);
  std::vector<lm::Token> shifted = read("shifts", context, shifts);
  LearnedWords out;
  if (doc.contains("skills") && doc["skills"].is_array()) {
    for (const json& skill : doc["skills"]) {
      if (!skill.is_string()) throw fail("\"skills\" must hold skill texts");
      out.skills.push_back(skill.get<std::string>());
    }
  }
  try {
    out.rows = lm::OutputRows(std::move(tokens), std::move(rows), model.config().n_embd, context, std::move(shifted), std::move(shifts));
    return out;
  } catch (const lm::LmError& e) {
    throw fail(e.what());
  }
}

}  // namespace saycan::planner
