// Typing errors mended before the model reads a request: what is mended, to what, and what is
// left alone (whole words of the vocabulary, short words, ties, words run into non-ASCII).
#include "planner/spelling.hpp"
#include "planner/planner.hpp"
#include "planner/run_json.hpp"
#include "planner_fixture.hpp"

#include <gtest/gtest.h>

using namespace saycan::planner;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

// A SentencePiece-style vocabulary of the given whole words ("▁word"), each with its score.
saycan::lm::Vocabulary vocabulary_of(const std::vector<std::pair<std::string, float>>& words) {
  saycan::lm::test::GgufWriter w;
  std::vector<std::string> tokens = {"<unk>", "ing",
                                     "\xE2\x96\x81"
                                     "a1b"};
  std::vector<float> scores = {0, -1, -1};
  for (const auto& [word, score] : words) {
    tokens.push_back("\xE2\x96\x81" + word);
    scores.push_back(score);
  }
  w.add_string("tokenizer.ggml.model", "llama");
  w.add_string_array("tokenizer.ggml.tokens", tokens);
  w.add_array("tokenizer.ggml.scores", scores);
  const auto bytes = w.bytes();
  const saycan::test::TempDir dir;
  return saycan::lm::Vocabulary::from_gguf(
      saycan::lm::GgufFile::open(dir.write("v.gguf", std::string(bytes.begin(), bytes.end()))), {});
}

const std::vector<std::string> kKitchen = {"pick up the pepsi can", "find a kettle chips", "go to the table",
                                           "put down the energy bar", "find a jalapeno chips"};

TEST(EditDistance, CountsASwapOfNeighboursAsOneEdit) {
  EXPECT_EQ(edit_distance("tabel", "table", 2), 1);
  EXPECT_EQ(edit_distance("chps", "chips", 2), 1);
  EXPECT_EQ(edit_distance("pepsy", "pepsi", 2), 1);
  EXPECT_EQ(edit_distance("engery", "energy", 2), 2);
  EXPECT_EQ(edit_distance("apple", "apple", 2), 0);
  EXPECT_EQ(edit_distance("", "abc", 5), 3);
}

TEST(EditDistance, StopsPastItsLimit) {
  EXPECT_EQ(edit_distance("sponge", "table", 1), 2);
  EXPECT_EQ(edit_distance("a", "abcdefgh", 2), 3);
}

TEST(SpellingCorrector, MendsAWordNoVocabularyHoldsToTheNearestKitchenWord) {
  const SpellingCorrector spelling(vocabulary_of({{"bring", -5}, {"me", -3}}), kKitchen);
  std::vector<Correction> mended;
  EXPECT_EQ(spelling.correct("bring me a pepsy and the chps, on the tabel!", &mended),
            "bring me a pepsi and the chips, on the table!");
  ASSERT_EQ(mended.size(), 3u);
  EXPECT_EQ(mended[0].typed, "pepsy");
  EXPECT_EQ(mended[0].read, "pepsi");
  EXPECT_EQ(corrections_text(mended), "pepsy -> pepsi, chps -> chips, tabel -> table");
}

TEST(SpellingCorrector, AllowsTwoEditsOnlyInLongWords) {
  const SpellingCorrector spelling(vocabulary_of({}), kKitchen);
  EXPECT_EQ(spelling.read_as("jalapenno"), "jalapeno");   // one edit
  EXPECT_EQ(spelling.read_as("jallapenno"), "jalapeno");  // two, in a word of ten letters
  EXPECT_EQ(spelling.read_as("engery"), "");              // two, in a word of six
}

TEST(SpellingCorrector, LeavesWholeWordsShortWordsAndTies) {
  // "pepsy" is a word of this vocabulary, so it is what was meant; "cam" is too short to judge.
  const SpellingCorrector spelling(vocabulary_of({{"pepsy", -9}}),
                                   std::vector<std::string>{"the cats and the bats", "pepsi"});
  EXPECT_EQ(spelling.correct("a pepsy, the cam"), "a pepsy, the cam");
  EXPECT_EQ(spelling.read_as("rats"), "");  // "cats" and "bats" are one edit each
  EXPECT_EQ(spelling.read_as("ing"), "");   // a piece inside words is no whole word
}

TEST(SpellingCorrector, OffersOnlyTheKitchensWords) {
  // "tidy" is a real word this vocabulary lacks: no kitchen word is near it, so it stays, where
  // the vocabulary's "tiny" is one edit away.
  const SpellingCorrector spelling(vocabulary_of({{"tiny", -7}, {"hungry", -8}}), kKitchen);
  EXPECT_EQ(spelling.read_as("tidy"), "");
  EXPECT_EQ(spelling.read_as("hungy"), "");
  EXPECT_EQ(spelling.read_as("zzzzzz"), "");
}

TEST(SpellingCorrector, ReadsLowerCaseAndLeavesWordsRunIntoOtherScripts) {
  const SpellingCorrector spelling(vocabulary_of({}), kKitchen);
  EXPECT_EQ(spelling.correct("Pepsy PEPSY, I said: the Coke"), "pepsi pepsi, i said: the coke");
  EXPECT_EQ(spelling.correct("pepsy\xC3\xA9 \xC3\xA9pepsy 42pepsy \xC3\x89"),
            "pepsy\xC3\xA9 \xC3\xA9pepsy 42pepsi \xC3\x89");
  EXPECT_EQ(spelling.correct(""), "");
}

TEST(SpellingCorrector, ShippedModelReadsAMistypedRequestAsMeant) {
  const auto* model = test::shipped_language_model();
  if (model == nullptr) GTEST_SKIP() << "models/saycan-lm.gguf is not there yet";
  Planner planner({model, 1}, test::shipped_affordance(test::kitchen_skills()), test::kitchen_skills());
  saycan::sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = planner.run("bring me the jalepeno chps", kitchen);
  EXPECT_EQ(result.instruction, "bring me the jalapeno chips");
  EXPECT_EQ(corrections_text(result.corrections), "jalepeno -> jalapeno, chps -> chips");
  EXPECT_EQ(result.final_state.objects.at("jalapeno chips"), "user") << to_json(result).dump(1);
  EXPECT_EQ(to_json(result).at("corrections").size(), 2u);

  PlannerOptions as_typed;
  as_typed.spelling = false;
  Planner literal({model, 1}, test::shipped_affordance(test::kitchen_skills()), test::kitchen_skills(), as_typed);
  saycan::sim::Kitchen again(shipped_robot(), shipped_scene());
  const auto typed = literal.run("bring me the jalepeno chps", again);
  EXPECT_EQ(typed.instruction, "bring me the jalepeno chps");
  EXPECT_TRUE(typed.corrections.empty());
}

}  // namespace
