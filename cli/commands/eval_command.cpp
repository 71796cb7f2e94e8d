// saycan eval: the planner over an instruction benchmark, plan and execution success per family,
// and per class for the lines that have one.
#include "bench/statistics.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "cli/planner_loading.hpp"
#include "cli/world_loading.hpp"
#include "planner/benchmark_file.hpp"
#include "planner/benchmark_run.hpp"
#include "planner/step_text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>

namespace saycan::cli {
namespace {

struct Tally {
  int n = 0, plan = 0, exec = 0, steps = 0;
  void add(const planner::BenchmarkOutcome& o) {
    ++n;
    plan += o.plan_success;
    exec += o.exec_success;
    steps += static_cast<int>(o.run.steps.size());
  }
  double share(int count) const { return n == 0 ? 0.0 : static_cast<double>(count) / n; }
  nlohmann::json json() const {
    return {{"n", n}, {"plan_success", share(plan)}, {"exec_success", share(exec)}, {"mean_steps", share(steps)}};
  }
};

std::string plan_text(const planner::RunResult& run) {
  std::string out;
  for (const auto& s : run.steps) out += (out.empty() ? "" : ", ") + s.chosen + (s.ok ? "" : " (failed)");
  return out;
}

// Why each failed step failed, so that a failure list tells a skill's fault from the plan's.
nlohmann::json failed_steps(const planner::RunResult& run) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : run.steps) {
    if (!s.ok) out.push_back({{"skill", s.chosen}, {"reason", s.reason}});
  }
  return out;
}

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("give the benchmark file, e.g. bench/instructions.jsonl");
  const FigureFloors floors(args);
  const auto plan_options = planner_options(args);
  const int seeds = static_cast<int>(args.integer_or("seeds", 1, 1, 1000));
  const bool tables = args.flag("tables");
  if (tables && args.flag("json")) throw UsageError("--tables prints the score tables as text: leave out --json");
  const std::size_t top = args.flag("all") ? 0 : kTableRows;
  std::function<void(const planner::StepRecord&)> print_step;
  if (tables)
    print_step = [&](const planner::StepRecord& step) {
      std::cout << planner::step_text(step, plan_options.mode, top) << "\n";
    };
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  auto instructions = planner::read_benchmark(args.positional().front(), scene);
  if (const auto only = args.names("only"); !only.empty()) {
    for (const auto& id : only) {
      if (std::none_of(instructions.begin(), instructions.end(), [&](const auto& i) { return i.id == id; })) {
        throw UsageError("no instruction with id '" + id + "' in " + args.positional().front());
      }
    }
    std::erase_if(instructions, [&](const auto& i) { return only.count(i.id) == 0; });
  }
  const auto registry = load_skills(args, scene, "eval");
  planner::check_skills(instructions, registry);
  // Before the language models, which take longer to load: a model of another robot is refused at once.
  const auto affordance = load_affordance(args, robot, scene, registry);
  const auto models = load_language_models(args);
  planner::Planner planner(models, affordance, registry, plan_options);

  const auto began = std::chrono::steady_clock::now();
  std::map<std::string, Tally> families, classes;
  Tally all;
  planner::FailureTally failure_tally;
  std::vector<double> decisions;
  nlohmann::json failures = nlohmann::json::array();
  const std::size_t total = instructions.size() * static_cast<std::size_t>(seeds);
  std::size_t done = 0;
  for (const auto& instruction : instructions) {
    for (int seed = 1; seed <= seeds; ++seed) {
      if (tables) {
        std::cout << "== " << instruction.id << " (seed " << seed << "): " << instruction.instruction << "\n";
      } else if (!args.flag("quiet")) {
        std::cerr << "\r\033[Keval " << done << "/" << total << " " << instruction.id << " (seed " << seed << ")"
                  << std::flush;
      }
      const auto outcome = planner::run_benchmark_instruction(planner, registry, robot, scene, instruction,
                                                              static_cast<std::uint64_t>(seed), print_step);
      if (tables) {
        std::cout << outcome.run.message << "; plan " << (outcome.plan_success ? "succeeded" : "failed")
                  << ", execution " << (outcome.exec_success ? "succeeded" : "failed") << "\n\n";
      }
      families[instruction.family].add(outcome);
      if (!instruction.instruction_class.empty()) classes[instruction.instruction_class].add(outcome);
      all.add(outcome);
      failure_tally.add(outcome);
      for (const auto& s : outcome.run.steps) decisions.push_back(s.decision_ms);
      if (!outcome.plan_success || !outcome.exec_success) {
        nlohmann::json failure = {{"id", instruction.id},
                                  {"seed", seed},
                                  {"instruction", instruction.instruction},
                                  {"plan_success", outcome.plan_success},
                                  {"exec_success", outcome.exec_success},
                                  {"end", planner::end_name(outcome.run.end)},
                                  {"steps", plan_text(outcome.run)},
                                  {"failed_steps", failed_steps(outcome.run)}};
        if (!instruction.instruction_class.empty()) failure["class"] = instruction.instruction_class;
        failures.push_back(std::move(failure));
      }
      ++done;
    }
  }
  if (!args.flag("quiet") && !tables) std::cerr << "\r\033[K";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  nlohmann::json out = all.json();
  out["families"] = nlohmann::json::object();
  for (const auto& [name, tally] : families) out["families"][name] = tally.json();
  if (!classes.empty()) {
    out["classes"] = nlohmann::json::object();
    for (const auto& [name, tally] : classes) out["classes"][name] = tally.json();
  }
  out["mode"] = planner::mode_name(plan_options.mode);
  out["seeds"] = seeds;
  out["decision_ms_median"] = bench::median(decisions);
  out["seconds"] = seconds;
  out["failures"] = failures;
  out.update(failure_tally.json());
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
    floors.check(out);
    return 0;
  }
  std::size_t width = 6;
  for (const auto& [name, tally] : families) width = std::max(width, name.size());
  for (const auto& [name, tally] : classes) width = std::max(width, name.size());
  const auto row = [&](const std::string& name, const Tally& t) {
    char line[160];
    std::snprintf(line, sizeof line, "%-*s %5d %6.2f %6.2f %6.1f\n", static_cast<int>(width), name.c_str(), t.n,
                  t.share(t.plan), t.share(t.exec), t.share(t.steps));
    std::cout << line;
  };
  const auto heading = [&](const char* what) {
    char line[160];
    std::snprintf(line, sizeof line, "%-*s %5s %6s %6s %6s\n", static_cast<int>(width), what, "n", "plan", "exec",
                  "steps");
    std::cout << line;
  };
  heading("family");
  for (const auto& [name, tally] : families) row(name, tally);
  row("all", all);
  if (!classes.empty()) {
    heading("class");
    for (const auto& [name, tally] : classes) row(name, tally);
  }
  char summary[160];
  std::snprintf(summary, sizeof summary, "mode %s, %d seed%s, decision median %.1f ms, %.0f s\n",
                planner::mode_name(plan_options.mode).c_str(), seeds, seeds == 1 ? "" : "s", bench::median(decisions),
                seconds);
  std::cout << summary << failure_tally.text() << "\n";
  floors.check(out);
  return 0;
}

}  // namespace

Command eval_command() {
  return {"eval", "run an instruction benchmark: plan and execution success per family and class",
          "usage: saycan eval FILE.jsonl [--mode M] [--seeds K] [--only IDS] [--tables] [--json] [--min KEY=VALUE]\n"
          "\n"
          "Runs the planner on every instruction of FILE (bench/instructions.jsonl, or any file of that\n"
          "form), each in a kitchen set up as its \"initial\" says, with the noise model on (grasps may\n"
          "slip, the base stops a little off), once per seed. Run k of an instruction draws its noise\n"
          "from k and the instruction's id: no two instructions share a draw, and --only repeats a run.\n"
          "A run is a plan success when the skills it chose, applied with their ideal effects, satisfy\n"
          "the instruction's \"success\" and it chose \"done\"; an execution success when the state the\n"
          "simulation really ended in satisfies it.\n"
          "Prints per family the runs, both success rates and the mean number of steps, and the same\n"
          "per class when lines have a \"class\" (bench/wild.jsonl: how the request is phrased); then how\n"
          "many runs retried a skill that had failed twice from the same unchanged state and how many\n"
          "ended right after a failed step.\n",
          join({{
                    {"seeds", "K", "runs per instruction, seeds 1..K (default 1)"},
                    {"only", "IDS", "only the instructions of these comma-separated ids (e.g. long-05,emb-08)"},
                    {"tables", "", "print each step's best rows as `saycan run` does, and each run's outcome"},
                    {"all", "", "with --tables, every skill's row"},
                    {"json", "",
                     "{\"families\": {name: {\"n\", \"plan_success\", \"exec_success\", \"mean_steps\"}}, \"classes\" "
                     "likewise when lines have a \"class\", \"n\", \"plan_success\", \"exec_success\", \"mean_steps\", "
                     "\"failures\": [...], \"retried_twice_failed_runs\", \"ended_after_failure_runs\", ...}"},
                    kQuietOption,
                    min_option("families.drawer.plan_success"),
                },
                kPlannerOptions,
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
