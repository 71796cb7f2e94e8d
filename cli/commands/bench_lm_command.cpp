// saycan bench lm: the language model's prompt processing and candidate scoring, held against
// llama.cpp on the same model and tokens in the same run when the peer program is there.
#include "bench/lm_benchmark.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "cli/world_loading.hpp"
#include "skills/builtin_skills.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <thread>

namespace saycan::cli {
namespace {

std::filesystem::path model_path(const Args& args) {
  if (const auto given = args.value("model")) return *given;
  const auto shipped = sim::models_dir() / "saycan-lm.gguf";
  if (!std::filesystem::exists(shipped))
    throw UsageError("no model: " + shipped.string() + " is not there, give --model GGUF");
  return shipped;
}

// The peer given with --peer, else the one a build configured with SAYCAN_PEER_DIR puts
// beside this executable; none when neither is there (the reason goes in `absent`).
std::optional<std::filesystem::path> find_peer(const Args& args, std::string& absent) {
  if (args.flag("no-peer")) {
    absent = "not run (--no-peer)";
    return std::nullopt;
  }
  if (const auto given = args.value("peer")) {
    if (!std::filesystem::is_regular_file(*given))
      throw std::runtime_error("peer program '" + *given + "' is not there");
    return *given;
  }
  std::error_code ec;
  const auto beside = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / "llama_peer";
  if (!ec && std::filesystem::is_regular_file(beside)) return beside;
  absent = "not available: no llama_peer beside saycan (build with scripts/peer-check, or give --peer PATH)";
  return std::nullopt;
}

void print_text(const std::filesystem::path& model, const bench::LmBenchmarkOptions& options,
                const bench::LmBenchmarkResult& r, const std::string& absent) {
  std::cout << "model      " << model.string() << "\n"
            << "prompt     " << r.prompt_tokens << " tokens; " << r.candidates << " candidates, " << r.candidate_tokens
            << " tokens; " << options.threads << (options.threads == 1 ? " thread" : " threads") << "; medians of "
            << options.repeats << " runs\n\n";
  std::cout << std::fixed << std::left << std::setw(26) << "" << std::right << std::setw(10) << "ours";
  if (r.peer) std::cout << std::setw(12) << "llama.cpp" << std::setw(9) << "ratio" << std::setw(10) << "target";
  std::cout << "\n";
  const auto row = [&](const std::string& what, double ours, double peer, double ratio, const std::string& target,
                       int digits) {
    std::cout << std::left << std::setw(26) << what << std::right << std::setprecision(digits);
    if (std::isnan(ours)) std::cout << std::setw(10) << "-";
    else std::cout << std::setw(10) << ours;
    if (r.peer)
      std::cout << std::setw(12) << peer << std::setprecision(2) << std::setw(9) << ratio << std::setw(10) << target;
    std::cout << "\n";
  };
  const auto& p = r.peer;
  row("prompt tokens/s", r.prompt_tokens_per_s, p ? p->prompt_tokens_per_s : NAN, r.prompt_ratio_vs_peer(), ">= 0.8",
      1);
  row("score step ms, batched", r.score_step_ms, p ? p->score_step_ms_batched : NAN, r.ratio_vs_peer_batched(),
      ">= 1.5", 2);
  if (p) row("score step ms, naive", NAN, p->score_step_ms_naive, r.ratio_vs_peer_naive(), ">= 10", 2);
  std::cout << std::left << std::setw(26) << "score step ms, among" << std::right << std::setprecision(2)
            << std::setw(10) << r.score_step_among_ms
            << (r.peer ? "  (the planner's: candidates among themselves)" : "") << "\n";
  std::cout << std::left << std::setw(26) << "resident MB" << std::right << std::setprecision(1) << std::setw(10)
            << r.rss_mb;
  if (p) std::cout << std::setw(12) << p->rss_mb;
  std::cout << "\n\n";
  if (r.load_average > std::thread::hardware_concurrency()) {
    std::cout << "Warning: the load average was " << std::setprecision(1) << r.load_average << " on "
              << std::thread::hardware_concurrency() << " cores; these figures are not representative.\n";
  }
  if (p) {
    std::cout << "Ratios: our prompt speed / llama.cpp's; llama.cpp's step time / ours. Largest difference of a\n"
                 "candidate's sum of log-probs from llama.cpp's: "
              << std::setprecision(4) << r.max_abs_logprob_diff() << "\n";
  } else {
    std::cout << "llama.cpp peer: " << absent << "\n";
  }
}

nlohmann::json to_json(const std::filesystem::path& model, const bench::LmBenchmarkOptions& options,
                       const bench::LmBenchmarkResult& r, const std::string& absent) {
  nlohmann::json out = {{"model", model.string()},
                        {"threads", options.threads},
                        {"repeats", options.repeats},
                        {"prompt_tokens", r.prompt_tokens},
                        {"candidates", r.candidates},
                        {"candidate_tokens", r.candidate_tokens},
                        {"prompt_tokens_per_s", r.prompt_tokens_per_s},
                        {"score_step_ms", r.score_step_ms},
                        {"score_step_among_ms", r.score_step_among_ms},
                        {"rss_mb", r.rss_mb},
                        {"load_average", r.load_average}};
  if (!r.peer) {
    out["peer"] = nullptr;
    out["peer_absent"] = absent;
    return out;
  }
  out["peer"] = options.peer->string();
  out["peer_prompt_tokens_per_s"] = r.peer->prompt_tokens_per_s;
  out["peer_score_step_ms_batched"] = r.peer->score_step_ms_batched;
  out["peer_score_step_ms_naive"] = r.peer->score_step_ms_naive;
  out["peer_naive_repeats"] = options.naive_repeats;
  out["peer_rss_mb"] = r.peer->rss_mb;
  out["prompt_ratio_vs_peer"] = r.prompt_ratio_vs_peer();
  out["ratio_vs_peer_batched"] = r.ratio_vs_peer_batched();
  out["ratio_vs_peer_naive"] = r.ratio_vs_peer_naive();
  out["max_abs_logprob_diff_vs_peer"] = r.max_abs_logprob_diff();
  return out;
}

int run(const Args& args) {
  const FigureFloors floors(args);
  bench::LmBenchmarkOptions options;
  options.repeats = static_cast<int>(args.integer_or("repeats", options.repeats, 1, 1000));
  options.naive_repeats = static_cast<int>(args.integer_or("naive-repeats", options.naive_repeats, 1, 1000));
  options.threads = static_cast<int>(args.integer_or("threads", options.threads, 1, 256));
  std::string absent;
  options.peer = find_peer(args, absent);
  const auto model_file = model_path(args);

  const auto scene = load_scene(args);
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  const auto texts = registry.texts();

  const auto model = lm::LanguageModel::load(model_file);
  const auto input = bench::planner_step_input(model.tokenizer(), texts);
  const auto result = bench::run_lm_benchmark(model_file, model, input, options);
  const auto out = to_json(model_file, options, result, absent);
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
  } else {
    print_text(model_file, options, result, absent);
  }
  floors.check(out);
  return 0;
}

}  // namespace

Command bench_lm_command() {
  return {"bench lm", "language-model benchmark: prompt speed and candidate scoring, against llama.cpp",
          "usage: saycan bench lm [--model GGUF] [--peer PATH | --no-peer] [--repeats N] [--naive-repeats N]\n"
          "                       [--threads T] [--json] [--min KEY=VALUE]\n"
          "\n"
          "Times the embedded language model on one planner step: a prompt of about 300 tokens (the\n"
          "few-shot header and more worked dialogues, a scene line, an instruction, a step done) and\n"
          "every skill text of the scene as a candidate. Reports prompt processing in tokens/s from\n"
          "an empty cache, the time to score all candidates after the cached prompt (their summed\n"
          "log-probabilities over the vocabulary, as llama.cpp computes them, and as the planner\n"
          "scores them by default, among themselves), and resident memory; medians over the repeats.\n"
          "\n"
          "In the same run, llama.cpp (the llama_peer program) is given the same model and token ids\n"
          "and measured three ways: prompt processing; scoring with the prompt decoded once and copied\n"
          "to one sequence per candidate, all candidates decoded in one batch; and naive scoring,\n"
          "prompt and candidate decoded afresh for each candidate. Ratios: our prompt speed over\n"
          "llama.cpp's (target >= 0.8), llama.cpp's step time over ours (targets >= 1.5 batched,\n"
          ">= 10 naive). A build configured with -DSAYCAN_PEER_DIR puts llama_peer beside saycan, where\n"
          "it is found; scripts/peer-check makes one. Without it, ours alone is measured, and said so.\n",
          join({{
                    {"model", "GGUF", "the model (default models/saycan-lm.gguf)"},
                    {"peer", "PATH", "the llama_peer program (default: beside saycan, if there)"},
                    {"no-peer", "", "measure ours alone"},
                    {"repeats", "N", "timed runs of each measurement, after one warm-up (default 5)"},
                    {"naive-repeats", "N", "timed runs of llama.cpp's naive scoring, the slow one (default 1)"},
                    {"threads", "T", "threads, for ours and llama.cpp (default 2)"},
                    {"json", "",
                     "{\"prompt_tokens_per_s\", \"score_step_ms\", \"score_step_among_ms\", \"rss_mb\", \"peer\", "
                     "\"peer_prompt_tokens_per_s\", "
                     "\"peer_score_step_ms_batched\", \"peer_score_step_ms_naive\", \"prompt_ratio_vs_peer\", "
                     "\"ratio_vs_peer_batched\", \"ratio_vs_peer_naive\", \"load_average\", ...}; \"peer\": null and "
                     "\"peer_absent\" (why) without llama.cpp"},
                    min_option("ratio_vs_peer_batched"),
                },
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
