// LanguageModel and TextScorer on random models that carry a real vocabulary: llama.cpp's
// tokenizer-only files in ../shared (these tests are skipped where ../shared is absent).
#include "lm/text_scorer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lm/gguf_error.hpp"
#include "lm/lm_error.hpp"
#include "random_model.hpp"

namespace saycan::lm {
namespace {

using test::make_random_model;
using test::RandomModelSpec;

const std::filesystem::path kVocabDir = std::filesystem::path(SAYCAN_SHARED_DIR) / "peer" / "llama.cpp-vocab";

const std::vector<std::string> kSkills = {" find an apple",      " pick up the apple", " pick up the coke can",
                                          " put down the apple", " go to the user",    " done"};
const std::string kPrompt = "Human: bring me an apple\nRobot: 1.";

class TextScorerTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(SAYCAN_SHARED_DIR)) {
      GTEST_SKIP() << "needs the shared data folder " << SAYCAN_SHARED_DIR
                   << " (../shared beside the checkout), which is absent here";
    }
    const std::string vocab_name = std::string(GetParam()) == "llama" ? "llama-spm" : "qwen2";
    vocab_.emplace(GgufFile::open(kVocabDir / ("ggml-vocab-" + vocab_name + ".gguf")));
    RandomModelSpec spec;
    spec.architecture = GetParam();
    spec.vocabulary = &*vocab_;
    path_ = dir_.write("model.gguf", make_random_model(spec).bytes);
  }

  std::optional<GgufFile> vocab_;
  test::TempDir dir_;
  std::filesystem::path path_;
};

// One test per architecture: writing a model with a 151k-token vocabulary takes seconds.
TEST_P(TextScorerTest, ScoresTextsAsTheSessionScoresTheirTokens) {
  const LanguageModel model = LanguageModel::load(path_);
  const Tokenizer& tokenizer = model.tokenizer();
  const Tokenizer reference = Tokenizer::from_gguf(*vocab_);
  EXPECT_EQ(tokenizer.size(), reference.size());
  EXPECT_EQ(model.config().n_vocab, reference.size());
  EXPECT_EQ(tokenizer.encode(kPrompt, true), reference.encode(kPrompt, true));

  TextScorer scorer(model, kSkills);
  ASSERT_EQ(scorer.candidates(), kSkills.size());
  const std::vector<CandidateScore> scores = scorer.score(kPrompt);
  Session session(model);
  session.set_prompt(tokenizer.encode(kPrompt, true));
  std::vector<std::vector<Token>> tokens;
  for (const std::string& skill : kSkills) tokens.push_back(tokenizer.encode_continuation(skill));
  const std::vector<CandidateScore> expected = session.score(tokens);
  ASSERT_EQ(scores.size(), kSkills.size());
  for (std::size_t i = 0; i < kSkills.size(); ++i) {
    EXPECT_NEAR(scores[i].sum_logprob, expected[i].sum_logprob, 1e-9) << kSkills[i];
    EXPECT_EQ(scores[i].tokens, tokens[i].size()) << kSkills[i];
  }

  // A prompt grown by a step: its new tokens and the candidates' trie are evaluated, not the
  // whole prompt (at most the old last token again, where the text's tokens change at the seam).
  const std::size_t prompt_tokens = tokenizer.encode(kPrompt, true).size();
  const std::size_t first = scorer.session().tokens_evaluated();
  const std::size_t trie = first - prompt_tokens;
  const std::string next = kPrompt + " find an apple, 2.";
  scorer.score(next);
  const std::size_t next_tokens = tokenizer.encode(next, true).size();
  EXPECT_LE(scorer.session().tokens_evaluated() - first, next_tokens - prompt_tokens + 1 + trie);

  // Room in the context is counted in tokens, the longest candidate's after the prompt.
  std::size_t longest = 0;
  for (const auto& t : tokens) longest = std::max(longest, t.size());
  const std::vector<Token> fill(scorer.session().n_ctx() - longest, tokens.front().front());
  EXPECT_TRUE(scorer.fits(fill));
  EXPECT_FALSE(scorer.fits(std::vector<Token>(fill.size() + 1, fill.front())));

  EXPECT_THROW(TextScorer(model, std::vector<std::string>{" done", ""}), LmError);
}

INSTANTIATE_TEST_SUITE_P(TextScorer, TextScorerTest, ::testing::Values("llama", "qwen2"));

TEST(LanguageModel, RefusesAMissingFileNamingIt) {
  try {
    LanguageModel::load("/nonexistent/model.gguf");
    FAIL() << "loaded";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/nonexistent/model.gguf"));
  }
}

// The fuzzer's model seeds (lm/fuzz/make_model_seeds.py) must stay models that load, tokenize
// and score, or mutations stop at the first layer that refuses them.
TEST(FuzzSeeds, AreModelsThatLoadAndScore) {
  for (const char* name : {"seed_llama_spm.gguf", "seed_qwen2_bpe.gguf"}) {
    const LanguageModel model = LanguageModel::load(std::filesystem::path(SAYCAN_LM_FUZZ_CORPUS_DIR) / name);
    const std::vector<std::string> candidates{" ab", " a b c"};
    TextScorer scorer(model, candidates, {.n_ctx = 0, .threads = 1});
    const std::vector<CandidateScore> scores = scorer.score("ab\nab");
    ASSERT_EQ(scores.size(), 2u) << name;
    EXPECT_LT(scores[0].sum_logprob, 0.0) << name;
    EXPECT_GT(scores[1].tokens, scores[0].tokens) << name;
  }
}

}  // namespace
}  // namespace saycan::lm
