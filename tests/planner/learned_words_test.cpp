// Words files (planner/learned_words_json.hpp) read without a model: a file of the model's
// digest and width gives its rows, and every way a file can be wrong is refused naming the file,
// the entry and the limit or type it broke, never with another exception or undefined behaviour
// (a "format" of another type, a context of 1e30 floats, a row value no float holds, a token id
// past the range of one).
#include "planner/learned_words.hpp"
#include "support/fifo.hpp"
#include "support/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

using namespace saycan;
using ::testing::HasSubstr;
using json = nlohmann::json;

namespace {

const planner::WordsModel kModel{"00000000feedf00d", 4};

// A file for kModel: two words of 4 + 2 floats, one shift of 2.
json tiny() {
  return json::parse(R"({"format": "saycan words 1", "model": "tiny.gguf", "model_digest": "00000000feedf00d",
    "n_embd": 4, "context_width": 2, "skills": ["wipe the table"],
    "words": [{"token": 7, "text": "▁wipe", "row": [0.5, -1.25, 3, 0, 0.001, -250]},
              {"token": 12, "text": "▁wave", "row": [1, 2, 3, 4, 5, 6]}],
    "shifts": [{"token": 3, "text": "▁go", "row": [0.25, -0.75]}]})");
}

std::string error(const std::string& text) {
  try {
    planner::parse_words(text, "tiny.words", kModel);
  } catch (const planner::WordsFileError& e) {
    return e.what();
  }
  return "(read)";
}

std::string error(const json& doc) { return error(doc.dump()); }

// tiny() with `value` at the JSON pointer `where`.
std::string error_with(const std::string& where, const json& value) {
  json doc = tiny();
  doc[json::json_pointer(where)] = value;
  return error(doc);
}

TEST(LearnedWords, ReadsTheRowsOfAFileForTheModel) {
  const auto words = planner::parse_words(tiny().dump(), "tiny.words", kModel);
  EXPECT_THAT(words.skills, ::testing::ElementsAre("wipe the table"));
  EXPECT_THAT(std::vector<lm::Token>(words.rows.tokens().begin(), words.rows.tokens().end()),
              ::testing::ElementsAre(7, 12));
  EXPECT_THAT(std::vector<lm::Token>(words.rows.shifted().begin(), words.rows.shifted().end()),
              ::testing::ElementsAre(3));
  EXPECT_EQ(words.rows.width(), 6u);
  EXPECT_FLOAT_EQ(words.rows.rows()[5], -250.0f);
  EXPECT_FLOAT_EQ(words.rows.shifts()[1], -0.75f);
  // A file written before the words read a context has neither the context nor shifts.
  json old = tiny();
  old.erase("context_width");
  old.erase("shifts");
  old["words"] = json::parse(R"([{"token": 7, "text": "▁wipe", "row": [0.5, -1.25, 3, 0]}])");
  EXPECT_EQ(planner::parse_words(old.dump(), "tiny.words", kModel).rows.width(), 4u);
}

TEST(LearnedWords, RefusesAnotherModelOrFormat) {
  EXPECT_THAT(
      error_with("/model_digest", "00000000deadbeef"),
      HasSubstr(
          "tiny.words: was learned for another model (tiny.gguf, digest 00000000deadbeef, not 00000000feedf00d)"));
  EXPECT_THAT(error_with("/format", "saycan words 2"),
              HasSubstr("tiny.words: a words file of format \"saycan words 2\", not \"saycan words 1\""));
  EXPECT_THAT(error_with("/n_embd", 8), HasSubstr("tiny.words: rows for a model of width 8, but this model's is 4"));
  EXPECT_THAT(error(json::array()),
              HasSubstr("tiny.words: not a words file (expected an object with \"format\": \"saycan words 1\")"));
  EXPECT_THAT(error_with("/wordz", json::array()), HasSubstr("tiny.words: unknown key 'wordz'"));
  EXPECT_THAT(error_with("/words/0/weight", 1),
              HasSubstr("tiny.words: words[0]: unknown key 'weight' (known: token, text, row)"));
}

TEST(LearnedWords, RefusesValuesOfTheWrongType) {
  // Each of these escaped as nlohmann's type_error, or read a float as a size, before.
  EXPECT_THAT(error_with("/format", 1), HasSubstr("tiny.words: not a words file"));
  EXPECT_THAT(error_with("/model_digest", 1),
              HasSubstr("tiny.words: \"model_digest\" must be a string of 16 hex digits"));
  EXPECT_THAT(error_with("/model", json::array()),
              HasSubstr("tiny.words: \"model\" must be a string (the model file's name), not an array"));
  EXPECT_THAT(error_with("/context_width", 1e30),
              HasSubstr("tiny.words: \"context_width\" must be a whole number from 0, not 1e+30"));
  EXPECT_THAT(error_with("/context_width", -1), HasSubstr("\"context_width\" must be a whole number from 0, not -1"));
  EXPECT_THAT(error_with("/context_width", "2"),
              HasSubstr("\"context_width\" must be a whole number from 0, not a string"));
  EXPECT_THAT(error_with("/n_embd", 4.0), HasSubstr("\"n_embd\" must be a whole number from 0, not 4.0"));
  EXPECT_THAT(error_with("/skills", "wipe the table"),
              HasSubstr("tiny.words: \"skills\" must be an array of skill texts, not a string"));
  EXPECT_THAT(error_with("/skills/0", 3),
              HasSubstr("tiny.words: skills[0]: a skill's text must be a non-empty string, not 3"));
  EXPECT_THAT(error_with("/words", json::object()), HasSubstr("tiny.words: \"words\" must be an array, not an object"));
  EXPECT_THAT(error_with("/shifts/0", 3),
              HasSubstr("tiny.words: shifts[0]: expected an object {\"token\", \"text\", \"row\"}, not 3"));
  EXPECT_THAT(error_with("/words/1/token", "12"),
              HasSubstr("tiny.words: words[1]: \"token\" must be a token id from 0 to 2147483647, not a string"));
  EXPECT_THAT(error_with("/words/1/token", 1.5),
              HasSubstr("words[1]: \"token\" must be a token id from 0 to 2147483647, not 1.5"));
  EXPECT_THAT(error_with("/words/1/text", 12), HasSubstr("words[1]: \"text\" must be a string, not 12"));
  EXPECT_THAT(error_with("/words/1/row/2", "3"),
              HasSubstr("tiny.words: words[1].row[2]: a string is not a finite number a float holds"));
  EXPECT_THAT(error_with("/words/1/row/2", nullptr),
              HasSubstr("words[1].row[2]: null is not a finite number a float holds"));
}

TEST(LearnedWords, RefusesNumbersNoFloatHoldsAndTokensOutOfRange) {
  EXPECT_THAT(error_with("/words/0/row/1", 1e300),
              HasSubstr("tiny.words: words[0].row[1]: 1e+300 is not a finite number a float holds"));
  EXPECT_THAT(error_with("/shifts/0/row/0", -3.5e38),
              HasSubstr("shifts[0].row[0]: -3.5e+38 is not a finite number a float holds"));
  std::string text = tiny().dump();
  text.replace(text.find("-250"), 4, "1e999");
  EXPECT_THAT(error(text), HasSubstr("tiny.words: not JSON: number overflow parsing '1e999'"));
  // A token id past an int32 would have wrapped to another token.
  EXPECT_THAT(error_with("/words/0/token", 2147483648u),
              HasSubstr("words[0]: \"token\" must be a token id from 0 to 2147483647, not 2147483648"));
  EXPECT_THAT(error_with("/words/0/token", -1),
              HasSubstr("words[0]: \"token\" must be a token id from 0 to 2147483647, not -1"));
  EXPECT_THAT(error_with("/shifts/0/token", 12), HasSubstr("tiny.words: output rows: token 12 is given twice"));
  EXPECT_THAT(error_with("/words/0/row", json::array({1, 2, 3, 4, 5})),
              HasSubstr("tiny.words: words[0]: needs a \"row\" of 6 numbers, not 5"));
}

TEST(LearnedWords, RefusesCountsPastTheirLimitsAndDeepNesting) {
  EXPECT_THAT(error_with("/context_width", planner::kWordsContextWidth + 1),
              HasSubstr("tiny.words: \"context_width\" is 65537, more than the limit of 65536"));
  EXPECT_THAT(error_with("/words", json::array_t(planner::kWordsTokens + 1, 0)),
              HasSubstr("tiny.words: \"words\" holds 65537 tokens, more than the limit of 65536"));
  EXPECT_THAT(error_with("/shifts", json::array_t(planner::kWordsTokens + 1, 0)),
              HasSubstr("\"shifts\" holds 65537 tokens, more than the limit of 65536"));
  EXPECT_THAT(error_with("/skills", json::array_t(planner::kWordsSkills + 1, "wipe the table")),
              HasSubstr("\"skills\" holds 10001, more than the limit of 10000"));
  std::string text = tiny().dump();
  text.replace(text.find("0.001"), 5, std::string(100, '[') + std::string(100, ']'));
  EXPECT_THAT(error(text),
              HasSubstr("tiny.words: not JSON: arrays and objects nested more than 64 deep (the limit for JSON)"));
  EXPECT_THAT(error(tiny().dump().substr(0, 40)), HasSubstr("tiny.words: not JSON: syntax error"));
}

TEST(LearnedWords, ReadsOnlyRegularFilesWithinTheSizeLimit) {
  test::TempDir dir;
  const auto error_of = [&](const std::filesystem::path& file) {
    try {
      planner::load_words(file, kModel);
    } catch (const planner::WordsFileError& e) {
      return std::string(e.what());
    }
    return std::string("(read)");
  };
  EXPECT_EQ(planner::load_words(dir.write("tiny.words", tiny().dump()), kModel).rows.tokens().size(), 2u);
  EXPECT_THAT(error_of(dir.path()), HasSubstr("not a regular file"));
  const test::Fifo fifo(dir / "fifo.words");
  EXPECT_THAT(error_of(fifo.path()), HasSubstr("not a regular file"));  // and does not block on it
  const auto big = dir.write("big.words", tiny().dump());
  std::filesystem::resize_file(big, planner::kWordsFileBytes + 1);
  EXPECT_THAT(error_of(big), HasSubstr("big.words: holds more than 64 MiB, the limit for a words file"));
}

}  // namespace
