#include "bench/motion_benchmark.hpp"

#include "bench/statistics.hpp"
#include "sim/arm_planner.hpp"
#include "sim/base_planner.hpp"
#include "sim/grasp_pose.hpp"
#include "sim/hull_excess.hpp"
#include "sim/simulated_robot.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <random>

namespace saycan::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPregraspStandoff = 0.10;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

MotionBenchmarkResult run_motion_benchmark(const sim::Robot& robot, const sim::Scene& scene,
                                           const MotionBenchmarkOptions& options, const Progress& progress) {
  MotionBenchmarkResult r;
  std::mt19937_64 rng(options.seed);
  sim::SimulatedRobot home(robot, scene);
  const sim::RobotState tucked = home.state();
  const auto& arm = *robot.arm;

  // Validity checks: the robot at each counter and the table with random arm configurations,
  // the states drawn before the clock starts so that only the check is timed.
  {
    progress("validity checks");
    sim::IkSolver sampler(arm);
    std::vector<sim::RobotState> states;
    for (const auto& loc : scene.locations()) {
      for (int i = 0; i < 500; ++i) {
        sim::RobotState s = tucked;
        s.base = loc.nav;
        arm.insert(sampler.random_configuration(rng), s.q);
        states.push_back(s);
      }
    }
    sim::CollisionWorld& world = home.world();
    // The check the planning loop makes (hulls in place of meshes), then the exact one that
    // every returned path passes; on a robot without meshes they are the same check.
    auto rate = [&](sim::CollisionWorld::Geometry geometry, double& share, double& per_cpu_second) {
      std::size_t checks = 0, collisions = 0;
      const auto began = Clock::now();
      const double cpu_began = thread_cpu_seconds();
      double elapsed = 0.0;
      while (elapsed < options.check_seconds) {
        for (const auto& s : states) collisions += world.in_collision(s, geometry) ? 1 : 0;
        checks += states.size();
        elapsed = seconds_since(began);
      }
      share = static_cast<double>(collisions) / static_cast<double>(checks);
      per_cpu_second = static_cast<double>(checks) / (thread_cpu_seconds() - cpu_began);
      return static_cast<double>(checks) / elapsed;
    };
    r.hulls = world.has_hulls();
    r.checks_per_second = rate(sim::CollisionWorld::Geometry::Hulls, r.check_collision_share, r.checks_per_cpu_second);
    r.exact_checks_per_second = r.checks_per_second;
    r.exact_check_collision_share = r.check_collision_share;
    r.exact_checks_per_cpu_second = r.checks_per_cpu_second;
    if (r.hulls) {
      r.exact_checks_per_second =
          rate(sim::CollisionWorld::Geometry::Exact, r.exact_check_collision_share, r.exact_checks_per_cpu_second);
    }
  }

  if (r.hulls) {
    progress("hulls against meshes");
    for (const auto& link : robot.model->links()) {
      for (const auto& c : link.collisions) {
        if (const double excess = sim::hull_excess(c.shape); excess > r.hull_excess_m) {
          r.hull_excess_m = excess;
          r.hull_excess_link = link.name;
        }
      }
    }
  }

  // Arm plans: tucked to 10 cm above an object, the robot at the object's location.
  {
    std::vector<const sim::SceneObject*> targets;
    for (const auto& o : scene.objects()) targets.push_back(&o);
    std::vector<double> times, cpu_times;
    for (int k = 0; k < options.queries; ++k) {
      progress("arm plan " + std::to_string(k + 1) + "/" + std::to_string(options.queries));
      const auto& object = *targets[static_cast<std::size_t>(k) % targets.size()];
      sim::RobotState start = tucked;
      start.base = scene.approach_pose(scene.location(object.place), object.pose.translation().head<2>());
      const double yaw = start.base.theta + std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
      const Eigen::Vector3d above =
          object.pose.translation() + Eigen::Vector3d(0, 0, 0.5 * object.height() + kPregraspStandoff);
      const auto target = sim::top_down_pose(above, yaw);
      sim::ArmPlanner planner(home.world(), arm);
      sim::PlanStatus status;
      std::string reason;
      if (planner.goal_configurations(start, target, 1, options.seed + 1000 + k, status, reason).empty()) continue;
      ++r.plan_reachable;
      sim::MotionOptions mo;
      mo.planner = options.planner;
      mo.time_limit = 1.0;
      mo.seed = options.seed + static_cast<std::uint64_t>(k);
      const auto began = Clock::now();
      const double cpu_began = thread_cpu_seconds();
      const auto plan = planner.plan_to_pose(start, target, mo);
      const double ms = seconds_since(began) * 1e3;
      cpu_times.push_back((thread_cpu_seconds() - cpu_began) * 1e3);
      times.push_back(ms);
      r.plan_solved += plan.ok() && ms <= 1000.0 ? 1 : 0;
    }
    r.plan_median_ms = median(times);
    r.plan_p95_ms = percentile(times, 0.95);
    r.plan_cpu_median_ms = median(cpu_times);
    r.plan_cpu_p95_ms = percentile(cpu_times, 0.95);
    r.plan_success_rate = r.plan_reachable ? static_cast<double>(r.plan_solved) / r.plan_reachable : 0.0;
  }

  // IK on reachable poses: the poses of random configurations, solved from the tucked pose.
  {
    progress("inverse kinematics");
    sim::IkSolver ik(arm);
    const Eigen::VectorXd seed = arm.extract(tucked.q);
    std::vector<double> times;
    int solved = 0;
    const int problems = std::max(options.queries * 10, 100);
    for (int k = 0; k < problems; ++k) {
      const auto target = arm.tip_pose(ik.random_configuration(rng));
      const auto began = Clock::now();
      const auto solution = ik.solve(target, seed, rng);
      times.push_back(seconds_since(began) * 1e6);
      if (!solution) continue;
      const auto reached = arm.tip_pose(solution->q);
      const bool close = (reached.translation() - target.translation()).norm() < 1e-3 &&
                         sim::orientation_error(target.linear(), reached.linear()).norm() < 0.01;
      solved += close ? 1 : 0;
    }
    r.ik_success_rate = static_cast<double>(solved) / problems;
    r.ik_median_us = median(times);
  }

  // Base plans between every ordered pair of named locations, arm tucked.
  {
    std::vector<double> times;
    sim::BasePlanner planner(home.world(), scene.floor_min(), scene.floor_max());
    int k = 0;
    for (const auto& from : scene.locations()) {
      for (const auto& to : scene.locations()) {
        if (&from == &to) continue;
        progress("base plan " + from.name + " -> " + to.name);
        sim::RobotState start = tucked;
        start.base = from.nav;
        sim::MotionOptions mo;
        mo.seed = options.seed + static_cast<std::uint64_t>(k++);
        const auto began = Clock::now();
        const auto plan = planner.plan(start, to.nav, mo);
        times.push_back(seconds_since(began) * 1e3);
        ++r.base_plans;
        r.base_solved += plan.ok() ? 1 : 0;
      }
    }
    r.base_plan_median_ms = median(times);
  }
  return r;
}

}  // namespace saycan::bench
