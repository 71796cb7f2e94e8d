// saycan bench motion: the motion-planning figures the README quotes.
#include "bench/motion_benchmark.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "cli/world_loading.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <thread>

namespace saycan::cli {
namespace {

int run(const Args& args) {
  const FigureFloors floors(args);
  bench::MotionBenchmarkOptions options;
  options.queries = static_cast<int>(args.integer_or("queries", options.queries, 1, 100000));
  options.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 62));
  options.planner = args.value_or("planner", options.planner);
  const bool quiet = args.flag("quiet");
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  const auto r = bench::run_motion_benchmark(robot, scene, options, [&](const std::string& step) {
    if (!quiet) std::cerr << "\r\033[K" << step << std::flush;
  });
  if (!quiet) std::cerr << "\r\033[K";

  const nlohmann::json out = {
      {"checks_per_second", r.checks_per_second},
      {"check_collision_share", r.check_collision_share},
      {"exact_checks_per_second", r.exact_checks_per_second},
      {"exact_check_collision_share", r.exact_check_collision_share},
      {"hulls", r.hulls},
      {"hull_excess_mm", r.hull_excess_m * 1e3},
      {"hull_excess_link", r.hull_excess_link},
      {"plan_median_ms", r.plan_median_ms},
      {"plan_p95_ms", r.plan_p95_ms},
      {"checks_per_cpu_second", r.checks_per_cpu_second},
      {"exact_checks_per_cpu_second", r.exact_checks_per_cpu_second},
      {"plan_cpu_median_ms", r.plan_cpu_median_ms},
      {"plan_cpu_p95_ms", r.plan_cpu_p95_ms},
      {"plan_success_rate", r.plan_success_rate},
      {"plan_reachable_queries", r.plan_reachable},
      {"ik_success_rate", r.ik_success_rate},
      {"ik_median_us", r.ik_median_us},
      {"base_plan_median_ms", r.base_plan_median_ms},
      {"base_plans", r.base_plans},
      {"base_plan_success_rate", r.base_plans ? static_cast<double>(r.base_solved) / r.base_plans : 0.0},
      {"queries", options.queries},
      {"seed", options.seed},
      {"planner", options.planner},
      {"hardware_threads", std::thread::hardware_concurrency()},
  };
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
    floors.check(out);
    return 0;
  }
  std::cout << std::fixed;
  std::cout << "validity checks     " << std::setprecision(0) << r.checks_per_second << " /s (one thread; "
            << std::setprecision(0) << r.check_collision_share * 100 << "% of sampled states collide)\n";
  if (r.hulls) {
    std::cout << "  on exact meshes   " << std::setprecision(0) << r.exact_checks_per_second << " /s ("
              << r.exact_check_collision_share * 100 << "% collide; the planning loop checks convex hulls)\n";
    std::cout << "  hull beyond mesh  at most " << std::setprecision(1) << r.hull_excess_m * 1e3 << " mm (link "
              << r.hull_excess_link << ")\n";
  }
  std::cout << "arm plans           median " << std::setprecision(2) << r.plan_median_ms << " ms, p95 " << r.plan_p95_ms
            << " ms (CPU " << r.plan_cpu_median_ms << ", " << r.plan_cpu_p95_ms << "), solved " << r.plan_solved << "/"
            << r.plan_reachable << " reachable (" << options.planner << ")\n";
  std::cout << "inverse kinematics  median " << std::setprecision(1) << r.ik_median_us << " us, success "
            << std::setprecision(3) << r.ik_success_rate << "\n";
  std::cout << "base plans          median " << std::setprecision(2) << r.base_plan_median_ms << " ms over "
            << r.base_plans << " location pairs, solved " << r.base_solved << "\n";
  floors.check(out);
  return 0;
}

}  // namespace

Command bench_motion_command() {
  return {"bench motion", "motion benchmark: validity checks, arm and base plans, IK",
          "usage: saycan bench motion [--queries N] [--seed S] [--planner NAME] [--json] [--quiet] [--min KEY=VALUE]\n"
          "\n"
          "Measures, in the scene: full-state validity checks per second (self + environment, one\n"
          "thread), arm plans from the tucked pose to pre-grasp poses above the objects, IK on\n"
          "reachable poses, and base plans between every pair of named locations.\n",
          join({{
                    {"queries", "N", "arm plans to time (default 50; IK uses ten times as many problems)"},
                    {"seed", "S", "seed of the queries and planners (default 1)"},
                    {"planner", "NAME", "OMPL planner for the arm (default RRTConnect)"},
                    {"json", "", "print one JSON object with the figures"},
                    kQuietOption,
                    min_option("plan_success_rate"),
                },
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
