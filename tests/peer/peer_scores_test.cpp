// The benchmark's two ways of scoring with llama.cpp (candidates as parallel sequences over
// the copied prompt, and prompt + candidate decoded afresh) compute what our trie scoring
// computes, so that `saycan bench lm` times the same work on both sides. Built only with
// SAYCAN_PEER_DIR; CTest label `peer`.
#include "bench/lm_benchmark.hpp"
#include "lm/random_model.hpp"
#include "lm/session.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace saycan::lm {
namespace {

// An architecture, and the window of its sliding layers (0: its default): one the prompt
// outgrows, so that the candidates, scored as a trie after the cached prompt, see only its end.
struct ScoresCase {
  const char* architecture;
  const char* vocabulary;  // ggml-vocab-<this>.gguf
  std::size_t sliding_window;
};

void PrintTo(const ScoresCase& c, std::ostream* os) { *os << c.architecture; }

class PeerScores : public ::testing::TestWithParam<ScoresCase> {};

TEST_P(PeerScores, BatchedAndNaiveEqualOurs) {
  const std::filesystem::path vocab_file = std::filesystem::path(SAYCAN_SHARED_DIR) / "peer" / "llama.cpp-vocab" /
                                           (std::string("ggml-vocab-") + GetParam().vocabulary + ".gguf");
  if (!std::filesystem::is_directory(SAYCAN_SHARED_DIR)) {
    GTEST_SKIP() << "needs the shared data folder " << SAYCAN_SHARED_DIR
                 << " (../shared beside the checkout), which is absent here";
  }
  const auto vocabulary = GgufFile::open(vocab_file);
  test::RandomModelSpec spec;
  spec.architecture = GetParam().architecture;
  if (GetParam().sliding_window != 0) spec.sliding_window = GetParam().sliding_window;
  spec.vocabulary = &vocabulary;
  const auto random = test::make_random_model(spec);
  const saycan::test::TempDir dir;
  const auto model_file = dir / "random.gguf";
  std::ofstream(model_file, std::ios::binary)
      .write(reinterpret_cast<const char*>(random.bytes.data()), static_cast<std::streamsize>(random.bytes.size()));

  // Shared prefixes ("pick up the"), a one-token candidate and a long one.
  const std::vector<std::string> skills = {"pick up the apple",     "pick up the coke can",
                                           "put down the apple",    "done",
                                           "find a jalapeno chips", "go to the close counter"};
  const auto model = LanguageModel::load(model_file);
  const auto input = bench::planner_step_input(model.tokenizer(), skills);
  Session session(model, {.n_ctx = 0, .threads = 2});
  session.set_prompt(input.prompt);
  const auto ours = session.score(input.candidates);

  bench::LmBenchmarkOptions options;
  options.repeats = 1;
  const auto peer = bench::run_peer_benchmark(SAYCAN_LLAMA_PEER, model_file, input, options);
  double worst = 0.0;
  for (std::size_t k = 0; k < skills.size(); ++k) {
    // llama.cpp keeps its KV cache in f16 here (its default), which moves a log-prob by a few
    // parts in 10^4; scoring the wrong position or sequence would move it by whole units.
    const double tolerance = 1e-3 * std::max(1.0, std::abs(ours[k].sum_logprob));
    EXPECT_NEAR(peer.sum_logprob[k], ours[k].sum_logprob, tolerance) << skills[k];
    EXPECT_NEAR(peer.sum_logprob_naive[k], ours[k].sum_logprob, tolerance) << skills[k];
    worst = std::max(worst, std::abs(peer.sum_logprob[k] - ours[k].sum_logprob));
  }
  std::cout << "  " << GetParam().architecture << ": a prompt of " << input.prompt.size()
            << " tokens; candidate log-prob largest difference " << worst << "\n";
}

INSTANTIATE_TEST_SUITE_P(Architectures, PeerScores,
                         ::testing::Values(ScoresCase{"llama", "llama-spm", 0}, ScoresCase{"phi3", "phi-3", 0},
                                           ScoresCase{"gemma2", "llama-spm", 16},
                                           ScoresCase{"gemma3", "llama-spm", 16}),
                         [](const ::testing::TestParamInfo<ScoresCase>& info) {
                           return std::string(info.param.architecture);
                         });

}  // namespace
}  // namespace saycan::lm
