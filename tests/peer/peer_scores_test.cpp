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

namespace saycan::lm {
namespace {

TEST(PeerScores, BatchedAndNaiveEqualOurs) {
  const std::filesystem::path vocab_file =
      std::filesystem::path(SAYCAN_SHARED_DIR) / "peer" / "llama.cpp-vocab" / "ggml-vocab-llama-spm.gguf";
  if (!std::filesystem::is_directory(SAYCAN_SHARED_DIR)) {
    GTEST_SKIP() << "needs the shared data folder " << SAYCAN_SHARED_DIR
                 << " (../shared beside the checkout), which is absent here";
  }
  const auto vocabulary = GgufFile::open(vocab_file);
  test::RandomModelSpec spec;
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
  for (std::size_t k = 0; k < skills.size(); ++k) {
    // llama.cpp keeps its KV cache in f16 here (its default), which moves a log-prob by a few
    // parts in 10^4; scoring the wrong position or sequence would move it by whole units.
    const double tolerance = 1e-3 * std::max(1.0, std::abs(ours[k].sum_logprob));
    EXPECT_NEAR(peer.sum_logprob[k], ours[k].sum_logprob, tolerance) << skills[k];
    EXPECT_NEAR(peer.sum_logprob_naive[k], ours[k].sum_logprob, tolerance) << skills[k];
  }
}

}  // namespace
}  // namespace saycan::lm
