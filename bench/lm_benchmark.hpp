// The language-model benchmark behind `saycan bench lm`: our engine's prompt processing and
// candidate scoring on one model, with the planner's prompt and the skill texts as candidates,
// and, in the same run, llama.cpp's on the very same token ids when its peer program is given.
#pragma once

#include "lm/language_model.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace saycan::bench {

struct LmBenchmarkInput {
  std::vector<lm::Token> prompt;                   // with BOS where the vocabulary asks for it
  std::vector<std::vector<lm::Token>> candidates;  // each as it continues the prompt
  std::size_t candidate_tokens() const;
};

// A step of the planner as it scores, about 300 tokens long: the planner's few-shot header
// with as many more worked dialogues as it takes, a scene line, an instruction and a step
// done; and " " + each skill text as the candidates, tokenized the way the planner does.
LmBenchmarkInput planner_step_input(const lm::Tokenizer& tokenizer, std::span<const std::string> skills);

struct LmBenchmarkOptions {
  int repeats = 5;        // timed runs of prompt processing and of batched scoring (after a warm-up)
  int naive_repeats = 1;  // of the peer's naive scoring, which re-decodes the prompt per candidate
  int threads = 2;
  std::optional<std::filesystem::path> peer;  // the llama_peer program; none: ours alone
};

// llama.cpp's figures (medians over the repeats).
struct PeerFigures {
  double prompt_tokens_per_s = 0.0;
  double score_step_ms_batched = 0.0;  // prompt cached once, candidates as parallel sequences in one batch
  double score_step_ms_naive = 0.0;    // prompt + candidate decoded afresh for each candidate
  double rss_mb = 0.0;
  std::vector<double> sum_logprob;        // per candidate, from the batched run
  std::vector<double> sum_logprob_naive;  // and from the naive one
};

// llama.cpp's figures on `input`, from the llama_peer program at `program`, run on the same
// model file with the same threads and repeats. Throws std::runtime_error naming the program.
PeerFigures run_peer_benchmark(const std::filesystem::path& program, const std::filesystem::path& model_file,
                               const LmBenchmarkInput& input, const LmBenchmarkOptions& options);

struct LmBenchmarkResult {
  std::size_t prompt_tokens = 0;
  std::size_t candidates = 0;
  std::size_t candidate_tokens = 0;
  double prompt_tokens_per_s = 0.0;  // from an empty cache, median
  double score_step_ms = 0.0;        // all candidates after the cached prompt, median
  // The same step as the planner scores it by default, among the candidates only, median
  double score_step_among_ms = 0.0;
  double rss_mb = 0.0;  // resident memory after the runs
  // The machine's 1-minute load average when the runs began: above its core count the
  // figures say more about the other processes than about either engine (llama.cpp's threads
  // spin while they wait for each other, and lose most when a core is taken from them).
  double load_average = 0.0;
  std::vector<double> sum_logprob;  // per candidate
  std::optional<PeerFigures> peer;

  // Only with a peer: ours / peer for prompt speed, peer / ours for the score step times, and
  // the largest difference of a candidate's sum of log-probs between the two.
  double prompt_ratio_vs_peer() const;
  double ratio_vs_peer_batched() const;
  double ratio_vs_peer_naive() const;
  double max_abs_logprob_diff() const;
};

LmBenchmarkResult run_lm_benchmark(const std::filesystem::path& model_file, const lm::LanguageModel& model,
                                   const LmBenchmarkInput& input, const LmBenchmarkOptions& options);

}  // namespace saycan::bench
