// saycan motion-demo: drives the base to an object's location and brings the gripper to a
// pre-grasp pose above it, both through planned and checked motions, and says what it did.
#include "cli/cli.hpp"
#include "cli/world_loading.hpp"
#include "sim/grasp_pose.hpp"
#include "sim/ik_solver.hpp"
#include "sim/simulated_robot.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace saycan::cli {
namespace {

constexpr double kPregraspStandoff = 0.10;  // m above the object's top

nlohmann::json report_json(const sim::MotionReport& r) {
  return {{"ok", r.ok},
          {"reason", r.reason},
          {"planning_ms", r.planning_seconds * 1e3},
          {"duration_s", r.duration},
          {"waypoints", r.waypoints}};
}

std::string pose_text(const sim::BasePose& p) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "(" << p.x << ", " << p.y << ", " << std::setprecision(0)
      << p.theta * 180.0 / M_PI << " deg)";
  return out.str();
}

int run(const Args& args) {
  const bool json = args.flag("json");
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  const auto& object = scene.object(args.value_or("object", "7up can"));
  sim::MotionOptions options;
  options.planner = args.value_or("planner", options.planner);
  options.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 62));

  sim::SimulatedRobot sim(robot, scene);
  const auto start = sim.state().base;
  const auto& target_location = scene.location(object.place);
  const auto approach = scene.approach_pose(target_location, object.pose.translation().head<2>());
  if (!json) std::cout << "robot at " << scene.start_location() << " " << pose_text(start) << ", arm tucked\n";

  const auto base = sim.move_base(approach, options);
  if (!json) {
    std::cout << std::fixed << std::setprecision(1);
    if (base.ok) {
      std::cout << "base: " << scene.start_location() << " -> " << target_location.name << " " << pose_text(approach)
                << ", planned in " << base.planning_seconds * 1e3 << " ms (" << options.planner << ", "
                << base.waypoints << " waypoints), driven in " << base.duration << " s\n";
    } else {
      std::cout << "base: " << base.reason << "\n";
    }
  }

  const Eigen::Vector3d above =
      object.pose.translation() + Eigen::Vector3d(0, 0, 0.5 * object.height() + kPregraspStandoff);
  const Eigen::Isometry3d target = sim::top_down_pose(above, sim.state().base.theta);
  sim::MotionReport arm;
  if (base.ok) arm = sim.move_arm_to_pose(target, options);
  const Eigen::Isometry3d reached = sim.tip_pose();
  const double position_error = (reached.translation() - target.translation()).norm();
  const double orientation_error = sim::orientation_error(target.linear(), reached.linear()).norm();
  if (!json) {
    if (!base.ok) {
      std::cout << "arm: not tried, the base did not get there\n";
    } else if (arm.ok) {
      std::cout << "arm: pre-grasp " << kPregraspStandoff * 100 << " cm above the " << object.name << ", planned in "
                << arm.planning_seconds * 1e3 << " ms (" << arm.waypoints << " waypoints), moved in " << arm.duration
                << " s; tool within " << std::setprecision(2) << position_error * 1e3 << " mm and "
                << std::setprecision(4) << orientation_error << " rad of the target\n";
    } else {
      std::cout << "arm: " << arm.reason << "\n";
    }
    std::cout << std::setprecision(1) << "simulated time " << sim.clock() << " s\n";
  } else {
    nlohmann::json out = {
        {"object", object.name},
        {"base", report_json(base)},
        {"arm", report_json(arm)},
        {"tool_position_error_m", position_error},
        {"tool_orientation_error_rad", orientation_error},
        {"simulated_seconds", sim.clock()},
        {"final_base", {sim.state().base.x, sim.state().base.y, sim.state().base.theta}},
    };
    std::cout << out.dump(2) << "\n";
  }
  if (!base.ok || !arm.ok) {
    std::cerr << "saycan motion-demo: " << (base.ok ? arm.reason : base.reason) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command motion_demo_command() {
  return {"motion-demo", "plan and execute a base move and a pick-approach motion",
          "usage: saycan motion-demo [--object NAME] [--planner NAME] [--seed S] [--json]\n"
          "\n"
          "Drives the base from the scene's start location to the location of an object, then\n"
          "moves the arm from its tucked pose to a pre-grasp pose 10 cm above the object, both\n"
          "planned with OMPL and checked with FCL, and prints what it did.\n",
          join({{
                    {"object", "NAME", "the object to approach (default: 7up can)"},
                    {"planner", "NAME", "OMPL planner: RRTConnect (default), RRTstar, PRM, BITstar, KPIECE1, ..."},
                    {"seed", "S", "planner seed (default 1); the same seed gives the same motions"},
                    {"json", "", "print one JSON object instead of text"},
                },
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
