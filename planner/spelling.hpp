// Typing errors in a request, mended before the language model reads it: "get me the jalepeno
// chps" is read as "get me the jalapeno chips". A word is left as it is when the model's vocabulary holds it
// whole (a token "▁word" or "Ġword"), or when it is shorter than four letters. Any other word
// becomes the word of the kitchen (the skills' texts, the prompt's worked dialogues) nearest
// to it, at most one edit away (two for words of seven letters or more; an edit is a letter
// inserted, dropped, replaced, or two neighbours swapped). When none is that near, or two are
// equally near, the model reads what was typed. Only the kitchen's words are offered: mended
// to the vocabulary's nearest frequent word, real words it lacks went wrong ("tidy" -> "tiny",
// "nudge" -> "budge").
//
// A small model trained on synthetic dialogues sees a mistyped object name as pieces it never
// learned, and a typo costs it the request ("chps" brought the water). Mending the text first
// is what a search box does; the run reports what it read (RunResult::corrections).
#pragma once

#include "lm/vocabulary.hpp"

#include <span>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace saycan::planner {

struct Correction {
  std::string typed;
  std::string read;
};

class SpellingCorrector {
 public:
  // `kitchen_texts`: the texts whose words are the kitchen's (skills, worked dialogues).
  SpellingCorrector(const lm::Vocabulary& vocabulary, std::span<const std::string> kitchen_texts);

  // The text in lower case, as the model was trained to read requests ("Bring me the Coke"
  // failed where "bring me the coke" did not), with its mistyped words mended, and what was
  // mended, in order, in `corrections` when given.
  std::string correct(std::string_view text, std::vector<Correction>* corrections = nullptr) const;

  // The word `typed` (lower case ASCII letters) is read as, or empty when it stays.
  std::string read_as(std::string_view typed) const;

 private:
  std::unordered_set<std::string> known_;          // whole words of the vocabulary and the kitchen
  std::vector<std::vector<std::string>> kitchen_;  // by length
};

// "jalepeno -> jalapeno, chps -> chips"
std::string corrections_text(std::span<const Correction> corrections);
// `read as "get me the jalapeno chips" (jalepeno -> jalapeno, chps -> chips)`, as a run tells
// a person or a client what it planned for; empty when nothing was mended.
std::string read_as_text(std::string_view read, std::span<const Correction> corrections);

// The optimal-string-alignment distance of a and b (a swap of neighbours is one edit), or
// limit + 1 when it is above `limit`.
int edit_distance(std::string_view a, std::string_view b, int limit);

}  // namespace saycan::planner
