// The JSON of a words file (planner/learned_words.hpp), read without the model it was learned
// for: what the file must match of the model, its digest and width, is given. Limits, each
// named in its error: the file 64 MiB, a context of 65,536 floats, 65,536 tokens in "words"
// and as many in "shifts", 10,000 skills; arrays and objects nested at most 64 deep
// (sim/json_reader.hpp); every value of a row a finite number a float holds.
#pragma once

#include "lm/output_rows.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace saycan::planner {

// "FILE: what", e.g. `saycan-lm.words: words[2].row[7]: 1e+300 is not a finite number a float holds`.
class WordsFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kWordsFormat = "saycan words 1";
inline constexpr std::size_t kWordsFileBytes = 64 << 20;
inline constexpr std::size_t kWordsContextWidth = 1 << 16;
inline constexpr std::size_t kWordsTokens = 1 << 16;  // in "words", and in "shifts"
inline constexpr std::size_t kWordsSkills = 10000;

struct LearnedWords {
  lm::OutputRows rows;
  std::vector<std::string> skills;  // whose words they are
};

// What a words file must match of the model it is read for.
struct WordsModel {
  std::string digest;  // FNV-1a 64 of the model's whole file, 16 hex digits
  std::size_t n_embd = 0;
};

// The words of `text`, the content of `file` (which only names it in errors), for `model`.
// Throws WordsFileError naming the file, the entry and the problem: not JSON or nested past the
// limit, not this format, another model, a key of the wrong type or unknown, a row of another
// width or with a value that is no finite float, a token id out of range or given twice, a
// count over its limit.
LearnedWords parse_words(const std::string& text, const std::string& file, const WordsModel& model);

}  // namespace saycan::planner
