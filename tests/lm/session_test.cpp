// Sessions: the KV cache extended equals recomputing, the longest common prefix is reused,
// candidates scored together through the token trie equal candidates scored alone, and the
// refusals (tokens outside the vocabulary, the context exceeded, nothing to score after).
#include "lm/session.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "lm/lm_error.hpp"
#include "random_model.hpp"

namespace saycan::lm {
namespace {

using test::as_span;
using test::make_random_model;
using test::RandomModel;
using test::RandomModelSpec;
using ::testing::HasSubstr;

class SessionTest : public ::testing::TestWithParam<const char*> {
 protected:
  SessionTest()
      : model_(make_random_model(spec(GetParam()))),
        net_(Transformer::from_gguf(GgufFile::from_bytes(as_span(model_.bytes), "random.gguf"))) {}

  static RandomModelSpec spec(const std::string& arch) {
    RandomModelSpec s;
    s.architecture = arch;
    s.type = arch == "llama" ? GgmlType::F32 : GgmlType::Q8_0;
    s.n_ctx = 256;
    s.seed = 5;
    // So that the candidates run with what these architectures add: Phi-3's long RoPE factors
    // (every session's context is past the original), Gemma's window, which the prompt outgrows.
    s.longrope_original_ctx = 8;
    s.longrope_attn_factor = 1.2f;
    s.sliding_window = 6;
    return s;
  }

  std::size_t n_vocab() const { return net_.config().n_vocab; }

  static std::vector<Token> concat(std::vector<Token> a, const std::vector<Token>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }

  // max |a - b| relative to max |b|.
  static double relative_error(std::span<const float> a, std::span<const float> b) {
    double worst = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      worst = std::max(worst, static_cast<double>(std::fabs(a[i] - b[i])));
      largest = std::max(largest, static_cast<double>(std::fabs(b[i])));
    }
    return worst / largest;
  }

  // The last row of logits_all(tokens) in a fresh session.
  std::vector<float> recomputed_last_logits(const std::vector<Token>& tokens) const {
    Session fresh(net_);
    const std::vector<float> all = fresh.logits_all(tokens);
    return {all.end() - static_cast<std::ptrdiff_t>(n_vocab()), all.end()};
  }

  // Σ log p of `candidate` after `prompt`, from logits_all over prompt + candidate.
  double logprob_alone(const std::vector<Token>& prompt, const std::vector<Token>& candidate) const {
    Session fresh(net_);
    const std::vector<float> all = fresh.logits_all(concat(prompt, candidate));
    double sum = 0.0;
    for (std::size_t i = 0; i < candidate.size(); ++i) {
      const float* row = &all[(prompt.size() - 1 + i) * n_vocab()];
      double z = 0.0;
      const float max = *std::max_element(row, row + n_vocab());
      for (std::size_t v = 0; v < n_vocab(); ++v) z += std::exp(static_cast<double>(row[v] - max));
      sum += row[candidate[i]] - (max + std::log(z));
    }
    return sum;
  }

  RandomModel model_;
  Transformer net_;
};

const std::vector<Token> kPrompt = {1, 17, 45, 3, 99, 120, 7, 7, 201, 33, 64, 2};

TEST_P(SessionTest, ExtendingThePromptEqualsRecomputingIt) {
  Session session(net_);
  session.set_prompt(kPrompt);
  EXPECT_EQ(session.tokens_evaluated(), kPrompt.size());
  const std::vector<Token> longer = concat(kPrompt, {5, 80, 81, 250});
  session.set_prompt(longer);
  EXPECT_EQ(session.tokens_evaluated(), longer.size());  // only the 4 new tokens were run
  EXPECT_LT(relative_error(session.last_logits(), recomputed_last_logits(longer)), 1e-5);
  EXPECT_THAT(session.prompt(), ::testing::ElementsAreArray(longer));
  // One token at a time, too.
  Session stepwise(net_);
  for (std::size_t n = 1; n <= longer.size(); ++n) stepwise.set_prompt(std::span(longer).first(n));
  EXPECT_EQ(stepwise.tokens_evaluated(), longer.size());
  EXPECT_LT(relative_error(stepwise.last_logits(), recomputed_last_logits(longer)), 1e-5);
}

TEST_P(SessionTest, SetPromptKeepsTheLongestCommonPrefix) {
  Session session(net_);
  session.set_prompt(concat(kPrompt, {10, 11, 12}));
  const std::size_t before = session.tokens_evaluated();
  // A different ending: only the tokens after the common prefix are evaluated.
  const std::vector<Token> other = concat(kPrompt, {20, 21});
  session.set_prompt(other);
  EXPECT_EQ(session.tokens_evaluated() - before, 2u);
  EXPECT_LT(relative_error(session.last_logits(), recomputed_last_logits(other)), 1e-5);
  // The same prompt again: nothing.
  session.set_prompt(other);
  EXPECT_EQ(session.tokens_evaluated() - before, 2u);
  // A prefix of the cached prompt: its last token is evaluated again for its logits.
  session.set_prompt(kPrompt);
  EXPECT_EQ(session.tokens_evaluated() - before, 3u);
  EXPECT_LT(relative_error(session.last_logits(), recomputed_last_logits(kPrompt)), 1e-5);
  // Nothing in common: all of it.
  const std::vector<Token> fresh = {9, 8, 7};
  session.set_prompt(fresh);
  EXPECT_EQ(session.tokens_evaluated() - before, 6u);
  EXPECT_LT(relative_error(session.last_logits(), recomputed_last_logits(fresh)), 1e-5);
  session.set_prompt({});
  EXPECT_TRUE(session.last_logits().empty());
  EXPECT_TRUE(session.prompt().empty());
}

TEST_P(SessionTest, LogitsAllRowsAreEachPrefixsLastLogits) {
  Session session(net_);
  const std::vector<float> all = session.logits_all(kPrompt);
  ASSERT_EQ(all.size(), kPrompt.size() * n_vocab());
  for (std::size_t n : {1u, 5u, 12u}) {
    const std::vector<float> last = recomputed_last_logits({kPrompt.begin(), kPrompt.begin() + static_cast<long>(n)});
    EXPECT_LT(relative_error(std::span(all).subspan((n - 1) * n_vocab(), n_vocab()), last), 1e-5) << n;
  }
  // The session now holds those tokens as its prompt.
  EXPECT_THAT(session.prompt(), ::testing::ElementsAreArray(kPrompt));
  EXPECT_LT(relative_error(session.last_logits(), recomputed_last_logits(kPrompt)), 1e-6);
}

// Candidates sharing prefixes, one a prefix of another, a duplicate, a single token.
const std::vector<std::vector<Token>> kCandidates = {
    {40, 41, 42, 43},         {40, 41, 42, 50}, {40, 41, 60}, {40, 41, 42}, {70},
    {71, 72, 73, 74, 75, 76}, {40, 41, 42, 43}, {70, 3},      {40, 90},
};

TEST_P(SessionTest, TheSameInputGivesTheSameBitsInEverySession) {
  Session a(net_);
  a.set_prompt(kPrompt);
  Session b(net_);
  b.set_prompt(std::vector<Token>{3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, 8, 9, 7, 9, 3, 2, 3, 8, 4, 6});
  b.score(std::vector<std::vector<Token>>{{1, 2, 3}});
  b.set_prompt(kPrompt);
  EXPECT_THAT(a.last_logits(), ::testing::ElementsAreArray(b.last_logits()));
  const std::vector<CandidateScore> sa = a.score(kCandidates), sb = b.score(kCandidates);
  for (std::size_t c = 0; c < sa.size(); ++c) EXPECT_EQ(sa[c].sum_logprob, sb[c].sum_logprob) << c;
}

TEST_P(SessionTest, ScoringTheTrieEqualsScoringEachCandidateAlone) {
  Session session(net_);
  session.set_prompt(kPrompt);
  const std::size_t before = session.tokens_evaluated();
  const std::vector<CandidateScore> scores = session.score(kCandidates);
  // 40 41 42 43 50 60 70 71..76 3 90: each distinct prefix once.
  EXPECT_EQ(session.tokens_evaluated() - before, 15u);
  ASSERT_EQ(scores.size(), kCandidates.size());
  for (std::size_t c = 0; c < kCandidates.size(); ++c) {
    const double alone = logprob_alone(kPrompt, kCandidates[c]);
    EXPECT_NEAR(scores[c].sum_logprob, alone, 1e-4) << "candidate " << c;
    EXPECT_EQ(scores[c].tokens, kCandidates[c].size());
    EXPECT_NEAR(scores[c].mean_logprob, alone / static_cast<double>(kCandidates[c].size()), 1e-4);
    EXPECT_LT(scores[c].sum_logprob, 0.0);
    // And scored alone through the session.
    const std::vector<std::vector<Token>> one = {kCandidates[c]};
    EXPECT_NEAR(session.score(one)[0].sum_logprob, alone, 1e-4) << "candidate " << c;
  }
  EXPECT_DOUBLE_EQ(scores[0].sum_logprob, scores[6].sum_logprob);
}

// Σ over the candidate's tokens of log p renormalised among the tokens that continue some
// candidate with the same prefix, each from logits_all over the prompt and that prefix.
double among_alone(const std::vector<Token>& prompt, const std::vector<Token>& candidate,
                   const std::vector<std::vector<Token>>& all, const Transformer& net) {
  double sum = 0.0;
  for (std::size_t i = 0; i < candidate.size(); ++i) {
    std::vector<Token> context = prompt;
    context.insert(context.end(), candidate.begin(), candidate.begin() + static_cast<long>(i));
    std::set<Token> next;
    for (const auto& other : all) {
      if (other.size() > i && std::equal(candidate.begin(), candidate.begin() + static_cast<long>(i), other.begin()))
        next.insert(other[i]);
    }
    Session fresh(net);
    const std::vector<float> logits = fresh.logits_all(context);
    const float* row = &logits[(context.size() - 1) * net.config().n_vocab];
    double z = 0.0;
    for (Token t : next) z += std::exp(static_cast<double>(row[t]));
    sum += row[candidate[i]] - std::log(z);
  }
  return sum;
}

TEST_P(SessionTest, ScoringAmongTheCandidatesRunsOnlyWhereTheyPart) {
  Session session(net_);
  session.set_prompt(kPrompt);
  const std::size_t before = session.tokens_evaluated();
  const std::vector<double> among = session.score_among(kCandidates);
  // Only 40, 41 and 42 have more than one child; 70's one child and 71..76 cost nothing.
  EXPECT_EQ(session.tokens_evaluated() - before, 3u);
  ASSERT_EQ(among.size(), kCandidates.size());
  for (std::size_t c = 0; c < kCandidates.size(); ++c) {
    EXPECT_NEAR(among[c], among_alone(kPrompt, kCandidates[c], kCandidates, net_), 1e-4) << "candidate " << c;
    EXPECT_LE(among[c], 0.0);
  }
  EXPECT_DOUBLE_EQ(among[0], among[6]);
  EXPECT_DOUBLE_EQ(among[4], among[7]) << "{70} and {70, 3} part nowhere after 70";
  double total = 0.0;  // the leaves' probabilities, each distinct path once, sum to one
  for (std::size_t c : {0u, 1u, 2u, 5u, 7u, 8u}) total += std::exp(among[c]);
  EXPECT_NEAR(total, 1.0, 1e-6);
  // One candidate alone parts from nothing.
  EXPECT_EQ(session.score_among(std::vector<std::vector<Token>>{{40, 41}})[0], 0.0);
  EXPECT_THAT(session.prompt(), ::testing::ElementsAreArray(kPrompt));
}

TEST_P(SessionTest, ScoringLeavesThePromptAsItWas) {
  Session session(net_);
  session.set_prompt(kPrompt);
  const std::vector<float> logits(session.last_logits().begin(), session.last_logits().end());
  const std::vector<CandidateScore> first = session.score(kCandidates);
  const std::vector<CandidateScore> second = session.score(kCandidates);
  for (std::size_t c = 0; c < first.size(); ++c) EXPECT_DOUBLE_EQ(first[c].sum_logprob, second[c].sum_logprob);
  EXPECT_THAT(session.prompt(), ::testing::ElementsAreArray(kPrompt));
  EXPECT_THAT(session.last_logits(), ::testing::ElementsAreArray(logits));
  // Extending the prompt after scoring sees no trace of the candidates.
  const std::vector<Token> longer = concat(kPrompt, {40, 41});
  session.set_prompt(longer);
  EXPECT_LT(relative_error(session.last_logits(), recomputed_last_logits(longer)), 1e-5);
}

TEST_P(SessionTest, RefusesTokensOutsideTheVocabulary) {
  Session session(net_);
  try {
    session.set_prompt(std::vector<Token>{1, 2, static_cast<Token>(n_vocab())});
    FAIL() << "accepted";
  } catch (const LmError& e) {
    EXPECT_STREQ(e.what(), "prompt: token 2 is id 256, outside the vocabulary of 256");
  }
  EXPECT_THROW(session.logits_all(std::vector<Token>{-1}), LmError);
  session.set_prompt(kPrompt);
  const std::vector<std::vector<Token>> bad = {{1}, {2, 999}};
  try {
    session.score(bad);
    FAIL() << "accepted";
  } catch (const LmError& e) {
    EXPECT_STREQ(e.what(), "candidate 1: token 1 is id 999, outside the vocabulary of 256");
  }
  const std::vector<std::vector<Token>> empty = {{1}, {}};
  EXPECT_THROW(session.score(empty), LmError);
}

TEST_P(SessionTest, RefusesToScoreWithoutAPrompt) {
  Session session(net_);
  try {
    session.score(kCandidates);
    FAIL() << "accepted";
  } catch (const LmError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no prompt"));
  }
}

TEST_P(SessionTest, RefusesToExceedTheContext) {
  Session session(net_, {.n_ctx = 16, .threads = 0});
  EXPECT_EQ(session.n_ctx(), 16u);
  EXPECT_EQ(Session(net_).n_ctx(), 256u);  // the model's own context length
  const std::vector<Token> seventeen(17, 5);
  try {
    session.set_prompt(seventeen);
    FAIL() << "accepted";
  } catch (const LmError& e) {
    EXPECT_STREQ(e.what(), "prompt of 17 tokens does not fit the context of 16");
  }
  EXPECT_THROW(session.logits_all(seventeen), LmError);
  session.set_prompt(kPrompt);  // 12 tokens: candidates of up to 4 fit
  const std::vector<std::vector<Token>> fits = {{1, 2, 3, 4}};
  EXPECT_EQ(session.score(fits).size(), 1u);
  const std::vector<std::vector<Token>> too_long = {{1}, {1, 2, 3, 4, 5}};
  try {
    session.score(too_long);
    FAIL() << "accepted";
  } catch (const LmError& e) {
    EXPECT_STREQ(e.what(), "score: a candidate of 5 tokens after the prompt of 12 does not fit the context of 16");
  }
  // The refusal left the session usable.
  EXPECT_NEAR(session.score(fits)[0].sum_logprob, logprob_alone(kPrompt, fits[0]), 1e-4);
}

TEST_P(SessionTest, ManyCandidatesAfterALongPrompt) {
  std::vector<Token> prompt;
  for (std::size_t i = 0; i < 150; ++i) prompt.push_back(static_cast<Token>((i * 37 + 11) % n_vocab()));
  std::vector<std::vector<Token>> candidates;
  for (Token a = 0; a < 6; ++a) {
    for (Token b = 0; b < 9; ++b) candidates.push_back({static_cast<Token>(10 + a), static_cast<Token>(30 + b), 5});
  }
  Session session(net_);
  session.set_prompt(prompt);
  const std::vector<CandidateScore> scores = session.score(candidates);
  for (std::size_t c : {0u, 13u, 53u}) {
    EXPECT_NEAR(scores[c].sum_logprob, logprob_alone(prompt, candidates[c]), 1e-4) << c;
  }
}

TEST_P(SessionTest, PredictGivesTheLogitsOfEachTokensPredecessorAndKeepsThePrompt) {
  Session session(net_);
  session.set_prompt(kPrompt);
  const std::vector<Token> continuation = {40, 41, 42, 43};
  const auto predicted = session.predict(continuation);
  ASSERT_EQ(predicted.logits.size(), continuation.size() * n_vocab());
  ASSERT_EQ(predicted.features.size(), continuation.size() * session.feature_width());
  EXPECT_EQ(session.feature_width(), net_.config().n_embd);
  Session fresh(net_);
  const std::vector<float> all = fresh.logits_all(concat(kPrompt, continuation));
  // Gemma's GELU rounds to half precision, so a float rounding that differs between the two
  // batches can move an activation by a half-precision step (see transformer_test.cpp).
  const double tolerance = std::string(GetParam()).starts_with("gemma") ? 1e-4 : 1e-5;
  for (std::size_t i = 0; i < continuation.size(); ++i) {
    EXPECT_LT(relative_error(std::span(predicted.logits).subspan(i * n_vocab(), n_vocab()),
                             std::span(all).subspan((kPrompt.size() - 1 + i) * n_vocab(), n_vocab())),
              tolerance)
        << i;
  }
  EXPECT_THAT(session.prompt(), ::testing::ElementsAreArray(kPrompt));
  EXPECT_LT(relative_error(session.last_logits(), recomputed_last_logits(kPrompt)), 1e-6);
  EXPECT_THROW(session.predict(std::vector<Token>{}), LmError);
}

TEST_P(SessionTest, OutputRowsSetTheirTokensLogitsFromTheFeaturesAndTheContext) {
  const std::size_t d = net_.config().n_embd;
  Session plain(net_);
  plain.set_prompt(kPrompt);
  const std::vector<Token> two = {40, 41}, one = {40};
  const auto before = plain.predict(two);
  // Token 41's row: zero over the hidden state, ones over a context of 3 floats.
  std::vector<float> row(d + 3, 0.0f);
  std::fill(row.end() - 3, row.end(), 1.0f);
  Transformer adapted = Transformer::from_gguf(GgufFile::from_bytes(as_span(model_.bytes), "random.gguf"));
  adapted.set_output_rows(OutputRows({41}, row, d, 3));
  Session with_context(adapted);
  const std::vector<float> context = {0.5f, 1.5f, 2.0f};
  with_context.set_context(context);
  with_context.set_prompt(kPrompt);
  const auto after = with_context.predict(two);
  EXPECT_EQ(with_context.feature_width(), d + 3);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_FLOAT_EQ(after.logits[i * n_vocab() + 41], 4.0f) << i;  // 0.5 + 1.5 + 2
    EXPECT_FLOAT_EQ(after.logits[i * n_vocab() + 40], before.logits[i * n_vocab() + 40]) << i;
    EXPECT_FLOAT_EQ(after.features[i * (d + 3) + d + 1], 1.5f);
  }
  // A shifted token keeps its logit and adds context · shift.
  Transformer shifted = Transformer::from_gguf(GgufFile::from_bytes(as_span(model_.bytes), "random.gguf"));
  shifted.set_output_rows(OutputRows({41}, row, d, 3, {40}, {1.0f, 0.0f, -1.0f}));
  Session with_shift(shifted);
  with_shift.set_context(context);
  with_shift.set_prompt(kPrompt);
  const auto moved = with_shift.predict(two);
  EXPECT_NEAR(moved.logits[40], before.logits[40] + 0.5f - 2.0f, 1e-5);
  EXPECT_THROW(OutputRows({41}, row, d, 3, {41}, {0.0f, 0.0f, 0.0f}), LmError);  // both kinds
  EXPECT_THROW(OutputRows({41}, row, d, 3, {40}, {0.0f}), LmError);              // a shift of another width
  // Without the context they were fitted with, the rows do not apply.
  Session without(adapted);
  without.set_prompt(kPrompt);
  EXPECT_FLOAT_EQ(without.predict(one).logits[41], before.logits[41]);
  // Rows of another width, or for a token past the vocabulary, are refused.
  EXPECT_THROW(adapted.set_output_rows(OutputRows({41}, std::vector<float>(d + 1), d + 1)), LmError);
  EXPECT_THROW(adapted.set_output_rows(OutputRows({static_cast<Token>(n_vocab())}, std::vector<float>(d), d)), LmError);
  EXPECT_THROW(OutputRows({41, 41}, std::vector<float>(2 * d), d), LmError);
  EXPECT_THROW(OutputRows({41}, std::vector<float>(d - 1), d), LmError);
}

INSTANTIATE_TEST_SUITE_P(Session, SessionTest, ::testing::Values("llama", "qwen2", "phi3", "gemma2", "gemma3"));

}  // namespace
}  // namespace saycan::lm
