// saycan bench decision: the planner's decision time with the skills given and with hundreds
// of composite skills added.
#include "bench/decision_benchmark.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "cli/planner_loading.hpp"
#include "cli/world_loading.hpp"
#include "planner/benchmark_file.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace saycan::cli {
namespace {

nlohmann::json times_json(const bench::DecisionTimes& t) {
  return {{"skills", t.skills}, {"steps", t.ms.size()}, {"median_ms", t.median_ms}, {"p90_ms", t.p90_ms}};
}

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("give the instructions' file, e.g. bench/instructions.jsonl");
  const FigureFloors floors(args);
  bench::DecisionBenchmarkOptions options_;
  options_.planner = planner_options(args);
  options_.skills = static_cast<std::size_t>(args.integer_or("skills", 551, 1, 100000));
  const auto count = static_cast<std::size_t>(args.integer_or("count", 10, 1, 100000));
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  auto instructions = planner::read_benchmark(args.positional().front(), scene);
  if (instructions.size() > count)
    instructions.erase(instructions.begin() + static_cast<std::ptrdiff_t>(count), instructions.end());
  const auto registry = load_skills(args, scene, "bench decision");
  if (options_.skills < registry.size()) {
    throw UsageError("--skills " + std::to_string(options_.skills) + " is fewer than the " +
                     std::to_string(registry.size()) + " skills there are already");
  }
  planner::check_skills(instructions, registry);
  const auto models = load_language_models(args);
  const bool quiet = args.flag("quiet");
  const std::size_t runs = 2 * instructions.size();
  const auto result = bench::run_decision_benchmark(
      models, [&](const skills::SkillRegistry& r) { return load_affordance(args, robot, scene, r); }, registry, robot,
      scene, instructions, options_,
      [&](std::size_t done) {
        if (!quiet) std::cerr << "\r\033[Kbench decision " << done << "/" << runs << std::flush;
      });
  if (!quiet) std::cerr << "\r\033[K";

  const nlohmann::json out = {{"base", times_json(result.base)},
                              {"extended", times_json(result.extended)},
                              {"ratio", result.ratio},
                              {"instructions", instructions.size()},
                              {"mode", planner::mode_name(options_.planner.mode)}};
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
    floors.check(out);
    return 0;
  }
  for (const auto* t : {&result.base, &result.extended}) {
    std::printf("%5zu skills: decision median %6.1f ms, p90 %6.1f ms over %zu steps\n", t->skills, t->median_ms,
                t->p90_ms, t->ms.size());
  }
  std::printf("%.2fx the time for %.2fx the skills\n", result.ratio,
              static_cast<double>(result.extended.skills) / static_cast<double>(result.base.skills));
  floors.check(out);
  return 0;
}

}  // namespace

Command bench_decision_command() {
  return {"bench decision", "decision time per step with hundreds of skills, against the skills alone",
          "usage: saycan bench decision FILE.jsonl [--skills N] [--count K] [--json] [--quiet] [--min KEY=VALUE]\n"
          "                             [planner options]\n"
          "\n"
          "Times the planner's decision at every step (the language model's and the value\n"
          "function's scores of every skill and the choice) on the first K instructions of FILE\n"
          "(bench/instructions.jsonl, or any file of that form), first with the skills there are,\n"
          "then with composite skills added until there are N in all, as SayCan scored 551 at\n"
          "every step. The composites are made from the scene's objects and locations (\"bring the\n"
          "apple to the table\": find, pick up, go to, put down); their texts share long prefixes,\n"
          "as a real skill library's do. Both run in one process, one after the other; medians\n"
          "and 90th percentiles over the steps.\n",
          join({{
                    {"skills", "N", "skills in all with the composites (default 551)"},
                    {"count", "K", "how many instructions, from the first (default 10)"},
                    {"json", "",
                     "{\"base\": {\"skills\", \"steps\", \"median_ms\", \"p90_ms\"}, \"extended\": {...}, \"ratio\", "
                     "\"instructions\", \"mode\"}"},
                    kQuietOption,
                    min_option("ratio"),
                },
                kPlannerOptions,
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
