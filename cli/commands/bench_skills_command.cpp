// saycan bench skills: wall time per skill family and rollouts per second.
#include "bench/skill_benchmark.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "cli/world_loading.hpp"
#include "skills/builtin_skills.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <thread>

namespace saycan::cli {
namespace {

constexpr std::size_t kFailuresShown = 5;  // a family's most frequent reasons

// The reasons most often given first; ties in the order of the text.
std::vector<std::pair<std::string, int>> most_frequent(const std::map<std::string, int>& failures) {
  std::vector<std::pair<std::string, int>> out(failures.begin(), failures.end());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (out.size() > kFailuresShown) out.resize(kFailuresShown);
  return out;
}

int run(const Args& args) {
  const FigureFloors floors(args);
  bench::SkillBenchmarkOptions options;
  options.rollouts = static_cast<int>(args.integer_or("rollouts", options.rollouts, 1, 10000000));
  options.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 40));
  options.threads =
      static_cast<int>(args.integer_or("threads", std::max(1U, std::thread::hardware_concurrency()), 1, 256));
  options.noise = !args.flag("no-noise");
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  const bool quiet = args.flag("quiet");
  const auto r = bench::run_skill_benchmark(robot, scene, registry, options, [&](int done) {
    if (!quiet) std::cerr << "\r\033[Krollouts " << done << "/" << options.rollouts << std::flush;
  });
  if (!quiet) std::cerr << "\r\033[K";

  nlohmann::json families = nlohmann::json::object();
  for (const auto& [name, f] : r.families) {
    families[name] = {{"median_ms", f.median_ms},
                      {"success_median_ms", f.success_median_ms},
                      {"success_rate", static_cast<double>(f.succeeded) / f.rollouts},
                      {"rollouts", f.rollouts}};
    if (args.flag("failures")) {
      nlohmann::json reasons = nlohmann::json::array();
      for (const auto& [reason, count] : most_frequent(f.failures))
        reasons.push_back({{"reason", reason}, {"count", count}});
      families[name]["failures"] = reasons;
    }
  }
  const nlohmann::json out = {{"families", families},         {"rollouts_per_second", r.rollouts_per_second},
                              {"rollouts", options.rollouts}, {"threads", options.threads},
                              {"noise", options.noise},       {"seed", options.seed}};
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
    floors.check(out);
    return 0;
  }
  std::cout << std::left << std::setw(14) << "family" << std::right << std::setw(10) << "rollouts" << std::setw(12)
            << "success" << std::setw(12) << "median ms" << std::setw(16) << "when it works\n";
  for (const auto& [name, f] : r.families) {
    std::cout << std::left << std::setw(14) << name << std::right << std::setw(10) << f.rollouts << std::setw(12)
              << std::fixed << std::setprecision(2) << static_cast<double>(f.succeeded) / f.rollouts << std::setw(12)
              << std::setprecision(2) << f.median_ms << std::setw(15) << f.success_median_ms << "\n";
    if (args.flag("failures")) {
      for (const auto& [reason, count] : most_frequent(f.failures))
        std::cout << std::setw(20) << count << "  " << reason << "\n";
    }
  }
  std::cout << std::setprecision(1) << r.rollouts_per_second << " rollouts/s on " << options.threads << " threads"
            << (options.noise ? " (noise on)" : "") << "\n";
  floors.check(out);
  return 0;
}

}  // namespace

Command bench_skills_command() {
  return {
      "bench skills", "skill benchmark: wall time per family, rollouts per second",
      "usage: saycan bench skills [--rollouts N] [--seed S] [--threads T] [--no-noise] [--failures] [--json]\n"
      "                          [--quiet] [--min KEY=VALUE]\n"
      "\n"
      "Runs rollouts of the real skills: each draws a random kitchen, then a skill (mostly one\n"
      "its text allows there), executes it in the simulation with the noise model on, and times\n"
      "it. Prints per family the rollouts, the share that succeeded, the median wall time of an\n"
      "execution and that of the executions that succeeded (the whole skill carried out).\n",
      join({{
                {"rollouts", "N", "how many (default 400)"},
                {"seed", "S", "seed of the kitchens and skills (default 1)"},
                {"threads", "T", "worker threads (default: one per core)"},
                {"no-noise", "", "exact execution: no grasp slips, no base pose error"},
                {"failures", "", "under each family, its five most frequent reasons for failing, with their counts"},
                {"json", "",
                 "{\"families\": {NAME: {\"median_ms\", \"success_median_ms\", \"success_rate\", \"rollouts\"}}, "
                 "\"rollouts_per_second\"}"},
                kQuietOption,
                min_option("families.pick.success_rate"),
            },
            kWorldOptions}),
      run};
}

}  // namespace saycan::cli
