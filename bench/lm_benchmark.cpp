#include "bench/lm_benchmark.hpp"

#include "base/child_process.hpp"
#include "bench/resident_memory.hpp"
#include "bench/statistics.hpp"
#include "lm/session.hpp"
#include "planner/prompt.hpp"

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace saycan::bench {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// A folder for the token files handed to the peer, removed with the object.
class ScratchDir {
 public:
  ScratchDir() : path_(std::filesystem::temp_directory_path() / ("saycan-bench-lm-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void write_tokens(std::ostream& out, std::span<const lm::Token> tokens) {
  for (std::size_t i = 0; i < tokens.size(); ++i) out << (i ? " " : "") << tokens[i];
  out << "\n";
}

double median_of(const nlohmann::json& peer, const char* key) {
  const auto runs = peer.at(key).get<std::vector<double>>();
  if (runs.empty()) throw std::runtime_error(std::string("the peer reported no ") + key);
  return median(runs);
}

}  // namespace

PeerFigures run_peer_benchmark(const std::filesystem::path& program, const std::filesystem::path& model_file,
                               const LmBenchmarkInput& input, const LmBenchmarkOptions& options) {
  const ScratchDir scratch;
  const auto prompt_file = scratch.path() / "prompt.txt";
  const auto candidates_file = scratch.path() / "candidates.txt";
  {
    std::ofstream prompt(prompt_file);
    write_tokens(prompt, input.prompt);
    std::ofstream candidates(candidates_file);
    for (const auto& c : input.candidates) write_tokens(candidates, c);
    if (!prompt || !candidates)
      throw std::runtime_error("cannot write the peer's token files in " + scratch.path().string());
  }
  const std::string text = base::run_program(
      {program.string(), "bench", model_file.string(), "--prompt-tokens", prompt_file.string(), "--candidates",
       candidates_file.string(), "--threads", std::to_string(options.threads), "--repeats",
       std::to_string(options.repeats), "--naive-repeats", std::to_string(options.naive_repeats)});
  try {
    const auto peer = nlohmann::json::parse(text);
    PeerFigures f;
    f.prompt_tokens_per_s = median_of(peer, "prompt_tokens_per_s_runs");
    f.score_step_ms_batched = median_of(peer, "score_step_ms_batched_runs");
    f.score_step_ms_naive = median_of(peer, "score_step_ms_naive_runs");
    f.rss_mb = peer.at("rss_mb").get<double>();
    f.sum_logprob = peer.at("sum_logprob_batched").get<std::vector<double>>();
    f.sum_logprob_naive = peer.at("sum_logprob_naive").get<std::vector<double>>();
    if (f.sum_logprob.size() != input.candidates.size() || f.sum_logprob_naive.size() != input.candidates.size()) {
      throw std::runtime_error("scored " + std::to_string(f.sum_logprob.size()) + " candidates, not " +
                               std::to_string(input.candidates.size()));
    }
    return f;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(program.string() + ": unreadable output: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(program.string() + ": " + e.what());
  }
}

std::size_t LmBenchmarkInput::candidate_tokens() const {
  std::size_t n = 0;
  for (const auto& c : candidates) n += c.size();
  return n;
}

LmBenchmarkInput planner_step_input(const lm::Tokenizer& tokenizer, std::span<const std::string> skills) {
  // Worked dialogues of the planner's form that lengthen its few-shot header, as many as bring
  // the prompt nearest kPromptTokens in this model's tokenizer: tokenizers differ by half on
  // these texts (a SentencePiece vocabulary trained on them against LLaMA's, say).
  static const std::vector<planner::Dialogue> more_dialogues = {
      {"Scene: at the close counter, holding nothing, drawer closed.",
       "leave the rice chips over at the far counter",
       {{"find a rice chips"}, {"pick up the rice chips"}, {"go to the far counter"}, {"put down the rice chips"}}},
      {"Scene: at the table, holding the pepsi can, drawer closed.",
       "this one goes in the trash can",
       {{"go to the trash can"}, {"put down the pepsi can"}}},
      {"Scene: at the far counter, holding nothing, drawer closed.",
       "I spilled my drink, can you help",
       {{"find a sponge"}, {"pick up the sponge"}, {"go to the user"}, {"put down the sponge"}}},
      {"Scene: at the trash can, holding nothing, drawer open.",
       "close the drawer and bring me a water bottle",
       {{"go to the close counter"},
        {"close the drawer"},
        {"find a water bottle"},
        {"pick up the water bottle"},
        {"go to the user"},
        {"put down the water bottle"}}},
      {"Scene: at the user, holding the orange, drawer closed.",
       "put the orange on the table and hand me the tea bottle",
       {{"go to the table"},
        {"put down the orange"},
        {"find a tea bottle"},
        {"pick up the tea bottle"},
        {"go to the user"},
        {"put down the tea bottle"}}},
  };
  constexpr std::size_t kPromptTokens = 300;
  // Step 2 of a two-part errand.
  const planner::Dialogue so_far = {"Scene: at the table, holding nothing, drawer closed.",
                                    "bring me an energy bar and throw away the coke can",
                                    {{"find an energy bar"}}};
  LmBenchmarkInput input;
  std::string header = planner::few_shot_header();
  for (std::size_t more = 0;; ++more) {
    auto tokens = tokenizer.encode(planner::step_prompt(header, so_far), true);  // BOS where the vocabulary asks for it
    const auto distance = [](std::size_t n) { return n > kPromptTokens ? n - kPromptTokens : kPromptTokens - n; };
    if (!input.prompt.empty() && distance(tokens.size()) >= distance(input.prompt.size())) break;
    input.prompt = std::move(tokens);
    if (more == more_dialogues.size()) break;
    header += planner::dialogue_text(more_dialogues[more]) + "\n";
  }
  for (const auto& skill : skills)
    input.candidates.push_back(tokenizer.encode_continuation(planner::candidate_text(skill)));
  return input;
}

double LmBenchmarkResult::prompt_ratio_vs_peer() const {
  return peer ? prompt_tokens_per_s / peer->prompt_tokens_per_s : NAN;
}
double LmBenchmarkResult::ratio_vs_peer_batched() const {
  return peer ? peer->score_step_ms_batched / score_step_ms : NAN;
}
double LmBenchmarkResult::ratio_vs_peer_naive() const { return peer ? peer->score_step_ms_naive / score_step_ms : NAN; }

double LmBenchmarkResult::max_abs_logprob_diff() const {
  if (!peer) return NAN;
  double diff = 0.0;
  for (std::size_t k = 0; k < sum_logprob.size(); ++k)
    diff = std::max(diff, std::abs(sum_logprob[k] - peer->sum_logprob[k]));
  return diff;
}

LmBenchmarkResult run_lm_benchmark(const std::filesystem::path& model_file, const lm::LanguageModel& model,
                                   const LmBenchmarkInput& input, const LmBenchmarkOptions& options) {
  if (input.prompt.empty() || input.candidates.empty())
    throw std::invalid_argument("the LM benchmark needs a prompt and candidates");
  lm::SessionOptions session_options;
  session_options.threads = options.threads;

  LmBenchmarkResult result;
  if (getloadavg(&result.load_average, 1) != 1) result.load_average = NAN;
  result.prompt_tokens = input.prompt.size();
  result.candidates = input.candidates.size();
  result.candidate_tokens = input.candidate_tokens();

  // Prompt processing from an empty cache, a fresh session each time; the first run warms up.
  std::vector<double> prompt_rates;
  for (int r = 0; r <= options.repeats; ++r) {
    lm::Session session(model, session_options);
    const auto t0 = Clock::now();
    session.set_prompt(input.prompt);
    const double ms = ms_since(t0);
    if (r > 0) prompt_rates.push_back(static_cast<double>(input.prompt.size()) / (ms / 1000.0));
  }
  result.prompt_tokens_per_s = median(prompt_rates);

  // One planner step: every candidate scored after the cached prompt.
  lm::Session session(model, session_options);
  session.set_prompt(input.prompt);
  std::vector<double> step_ms;
  for (int r = 0; r <= options.repeats; ++r) {
    const auto t0 = Clock::now();
    const auto scores = session.score(input.candidates);
    const double ms = ms_since(t0);
    if (r > 0) step_ms.push_back(ms);
    result.sum_logprob.clear();
    for (const auto& s : scores) result.sum_logprob.push_back(s.sum_logprob);
  }
  result.score_step_ms = median(step_ms);
  // The planner's own step: the candidates' probabilities among themselves (Session::score_among).
  std::vector<double> among_ms;
  for (int r = 0; r <= options.repeats; ++r) {
    const auto t0 = Clock::now();
    session.score_among(input.candidates);
    if (r > 0) among_ms.push_back(ms_since(t0));
  }
  result.score_step_among_ms = median(among_ms);
  result.rss_mb = resident_memory_mb();

  if (options.peer) result.peer = run_peer_benchmark(*options.peer, model_file, input, options);
  return result;
}

}  // namespace saycan::bench
