// The motion benchmark behind `saycan bench motion`: validity checks per second, arm plans
// from the tucked pose to pre-grasp poses over the objects, IK on reachable poses, and base
// plans between the named locations, all measured in the given scene.
#pragma once

#include "sim/robot.hpp"
#include "sim/scene.hpp"

#include <cstdint>
#include <functional>
#include <string>

namespace saycan::bench {

struct MotionBenchmarkOptions {
  int queries = 50;  // arm plans and IK problems
  std::uint64_t seed = 1;
  std::string planner = "RRTConnect";
  double check_seconds = 1.0;  // how long the validity-check loop runs
};

struct MotionBenchmarkResult {
  double checks_per_second = 0.0;        // the planning loop's check: hulls where links have meshes
  double check_collision_share = 0.0;    // of the sampled states checked, how many collide
  double exact_checks_per_second = 0.0;  // the exact shapes, as returned paths are checked
  double exact_check_collision_share = 0.0;
  bool hulls = false;            // whether the planning loop checks hulls (some link has a mesh)
  double hull_excess_m = 0.0;    // the farthest any link's hull reaches beyond its mesh (sim/hull_excess.hpp)
  std::string hull_excess_link;  // the link it is measured on
  double plan_median_ms = 0.0;
  double plan_p95_ms = 0.0;
  // The same in the thread's CPU time, which other work on the machine leaves as it is.
  double checks_per_cpu_second = 0.0;
  double exact_checks_per_cpu_second = 0.0;
  double plan_cpu_median_ms = 0.0;
  double plan_cpu_p95_ms = 0.0;
  double plan_success_rate = 0.0;
  int plan_reachable = 0;  // queries whose goal has a collision-free IK solution
  int plan_solved = 0;
  double ik_success_rate = 0.0;
  double ik_median_us = 0.0;
  double base_plan_median_ms = 0.0;
  int base_plans = 0;
  int base_solved = 0;
};

using Progress = std::function<void(const std::string&)>;

MotionBenchmarkResult run_motion_benchmark(const sim::Robot& robot, const sim::Scene& scene,
                                           const MotionBenchmarkOptions& options, const Progress& progress);

}  // namespace saycan::bench
