#include "planner/learned_words_json.hpp"

#include "lm/lm_error.hpp"
#include "sim/json_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>

namespace saycan::planner {
namespace {

using json = nlohmann::json;

// A value as a message names it: "3.5", "null", "a string", "an array".
std::string shown(const json& v) {
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return v.dump();
}

class WordsReader {
 public:
  WordsReader(const std::string& file, const WordsModel& model) : file_(file), model_(model) {}

  LearnedWords read(const std::string& text) {
    json parsed;
    try {
      parsed = sim::parse_json(text);
    } catch (const sim::NotJsonError& e) {
      fail("not JSON: " + std::string(e.what()) + (e.byte ? " (at byte " + std::to_string(*e.byte) + ")" : ""));
    }
    const json& doc = parsed;
    const std::string expected = std::string("(expected an object with \"format\": \"") + kWordsFormat + "\")";
    if (!doc.is_object()) fail(std::string("not a words file ") + expected);
    for (const auto& [key, value] : doc.items()) {
      static constexpr std::string_view kKeys[] = {"format",        "model",  "model_digest", "n_embd",
                                                   "context_width", "skills", "words",        "shifts"};
      if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
        fail("unknown key '" + key +
             "' (known: format, model, model_digest, n_embd, context_width, skills, words, shifts)");
      }
    }
    if (!doc.contains("format") || !doc["format"].is_string()) fail(std::string("not a words file ") + expected);
    if (doc["format"] != kWordsFormat)
      fail("a words file of format \"" + doc["format"].get<std::string>() + "\", not \"" + kWordsFormat + "\"");
    if (doc.contains("model") && !doc["model"].is_string())
      fail("\"model\" must be a string (the model file's name), not " + shown(doc["model"]));
    if (!doc.contains("model_digest") || !doc["model_digest"].is_string())
      fail("\"model_digest\" must be a string of 16 hex digits");
    const std::string& digest = doc["model_digest"].get_ref<const std::string&>();
    if (digest != model_.digest) {
      fail("was learned for another model (" +
           (doc.contains("model") ? doc["model"].get<std::string>() : std::string("?")) + ", digest " + digest +
           ", not " + model_.digest + "): run saycan learn-skill again for this one");
    }
    if (doc.contains("n_embd") &&
        count(doc["n_embd"], "n_embd", std::numeric_limits<std::size_t>::max()) != model_.n_embd) {
      fail("rows for a model of width " + doc["n_embd"].dump() + ", but this model's is " +
           std::to_string(model_.n_embd));
    }
    // Files written before the words read a context have none.
    const std::size_t context =
        doc.contains("context_width") ? count(doc["context_width"], "context_width", kWordsContextWidth) : 0;
    if (!doc.contains("words")) fail("no \"words\" array");
    std::vector<float> rows, shifts;
    std::vector<lm::Token> tokens = listed(doc["words"], "words", model_.n_embd + context, rows);
    std::vector<lm::Token> shifted =
        doc.contains("shifts") ? listed(doc["shifts"], "shifts", context, shifts) : std::vector<lm::Token>{};
    LearnedWords out;
    if (doc.contains("skills")) {
      const json& skills = doc["skills"];
      if (!skills.is_array()) fail("\"skills\" must be an array of skill texts, not " + shown(skills));
      if (skills.size() > kWordsSkills)
        fail("\"skills\" holds " + std::to_string(skills.size()) + ", more than the limit of " +
             std::to_string(kWordsSkills));
      for (std::size_t i = 0; i < skills.size(); ++i) {
        if (!skills[i].is_string() || skills[i].get_ref<const std::string&>().empty()) {
          fail("skills[" + std::to_string(i) + "]: a skill's text must be a non-empty string, not " + shown(skills[i]));
        }
        out.skills.push_back(skills[i].get<std::string>());
      }
    }
    try {
      out.rows = lm::OutputRows(std::move(tokens), std::move(rows), model_.n_embd, context, std::move(shifted),
                                std::move(shifts));
    } catch (const lm::LmError& e) {
      fail(e.what());
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw WordsFileError(file_ + ": " + what); }

  // A count or a width: an integer from 0 to `limit`.
  std::size_t count(const json& v, const std::string& where, std::size_t limit) const {
    if (!v.is_number_unsigned()) fail("\"" + where + "\" must be a whole number from 0, not " + shown(v));
    const auto n = v.get<std::uint64_t>();
    if (n > limit)
      fail("\"" + where + "\" is " + std::to_string(n) + ", more than the limit of " + std::to_string(limit));
    return static_cast<std::size_t>(n);
  }

  // The tokens of `entries` ("words" or "shifts"), their rows of `width` floats appended to `values`.
  std::vector<lm::Token> listed(const json& entries, const std::string& key, std::size_t width,
                                std::vector<float>& values) const {
    if (!entries.is_array()) fail("\"" + key + "\" must be an array, not " + shown(entries));
    if (entries.size() > kWordsTokens) {
      fail("\"" + key + "\" holds " + std::to_string(entries.size()) + " tokens, more than the limit of " +
           std::to_string(kWordsTokens));
    }
    std::vector<lm::Token> tokens;
    for (std::size_t j = 0; j < entries.size(); ++j) {
      const std::string at = key + "[" + std::to_string(j) + "]";
      const json& w = entries[j];
      if (!w.is_object()) fail(at + ": expected an object {\"token\", \"text\", \"row\"}, not " + shown(w));
      for (const auto& [name, value] : w.items()) {
        if (name != "token" && name != "text" && name != "row")
          fail(at + ": unknown key '" + name + "' (known: token, text, row)");
      }
      if (!w.contains("token") || !w["token"].is_number_unsigned() ||
          w["token"].get<std::uint64_t>() > std::numeric_limits<lm::Token>::max()) {
        fail(at + ": \"token\" must be a token id from 0 to " + std::to_string(std::numeric_limits<lm::Token>::max()) +
             (w.contains("token") ? ", not " + shown(w["token"]) : std::string(", and is missing")));
      }
      if (w.contains("text") && !w["text"].is_string())
        fail(at + ": \"text\" must be a string, not " + shown(w["text"]));
      if (!w.contains("row") || !w["row"].is_array() || w["row"].size() != width) {
        fail(at + ": needs a \"row\" of " + std::to_string(width) + " numbers" +
             (w.contains("row") && w["row"].is_array() ? ", not " + std::to_string(w["row"].size()) : std::string()));
      }
      tokens.push_back(static_cast<lm::Token>(w["token"].get<std::uint64_t>()));
      const json& row = w["row"];
      for (std::size_t i = 0; i < row.size(); ++i) {
        const json& x = row[i];
        const double v = x.is_number() ? x.get<double>() : std::numeric_limits<double>::quiet_NaN();
        if (!std::isfinite(v) || std::abs(v) > std::numeric_limits<float>::max()) {
          fail(at + ".row[" + std::to_string(i) + "]: " + shown(x) + " is not a finite number a float holds");
        }
        values.push_back(static_cast<float>(v));
      }
    }
    return tokens;
  }

  const std::string& file_;
  const WordsModel& model_;
};

}  // namespace

LearnedWords parse_words(const std::string& text, const std::string& file, const WordsModel& model) {
  return WordsReader(file, model).read(text);
}

}  // namespace saycan::planner
