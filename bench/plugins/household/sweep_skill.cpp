#include "sweep_skill.hpp"

#include "come_to_rest.hpp"
#include "sim/grasp_pose.hpp"
#include "skills/execution.hpp"
#include "stance.hpp"

#include <cmath>
#include <numbers>

namespace saycan::household {
namespace {

// Heights of the tool above the floor, lowest first: the first the arm reaches is swept at.
constexpr double kHeights[] = {0.03, 0.10, 0.20, 0.30, 0.40, 0.50, 0.60};
// Where the strokes are centred: this far from the arm's base, straight ahead of the robot,
// then to its left and right (ahead, a counter or the table may stand on the floor).
constexpr double kDistances[] = {0.50, 0.40};
constexpr double kSides[] = {0.0, std::numbers::pi / 2, -std::numbers::pi / 2};
constexpr double kHalfStroke = 0.15;  // m to either side of the centre
constexpr int kStrokes = 3;           // across and back, and across again
constexpr double kLiftAfter = 0.10;   // m: up off the floor before the arm tucks
// A reach that the planner cannot find within this is given up for the next candidate: of up
// to 42 candidates, most that fail do so at once (no IK), and a slow one is rarely the lowest.
constexpr double kReachTimeLimit = 0.25;  // s

}  // namespace

SweepSkill::SweepSkill() : Skill("sweep the floor", {"sweep", std::nullopt, std::nullopt}) {}

skills::SkillOutcome SweepSkill::execute(sim::Kitchen& kitchen) const {
  skills::Execution run(kitchen);
  auto& sim = kitchen.sim();
  if (!kitchen.robot_location())
    return run.refuse("the robot must stand at a location to sweep the floor (it is between locations)");
  if (sim.held()) return run.refuse("the gripper must be empty to sweep the floor (it holds the " + *sim.held() + ")");

  auto& world = kitchen.world();
  world.pose(sim.state());
  const Eigen::Vector2d shoulder = world.link_poses_world()[kitchen.robot().arm->base_link()].translation().head<2>();
  const double heading = sim.state().base.theta;

  // The lowest reachable stroke centre; the first reach that succeeds is the one the arm makes.
  std::string why = "no pose was tried";
  std::optional<Eigen::Isometry3d> centre;
  Eigen::Vector3d across;
  for (const double height : kHeights) {
    for (const double side : kSides) {
      for (const double distance : kDistances) {
        const double direction = heading + side;
        const Eigen::Vector2d at = shoulder + distance * Eigen::Vector2d(std::cos(direction), std::sin(direction));
        const Eigen::Isometry3d tool = sim::top_down_pose(Eigen::Vector3d(at.x(), at.y(), height), heading);
        sim::MotionOptions options;
        options.time_limit = kReachTimeLimit;
        const auto report = sim.move_arm_to_pose(tool, options);
        if (!report.ok) {
          why = report.reason;
          continue;
        }
        centre = tool;
        across = Eigen::Vector3d(-std::sin(direction), std::cos(direction), 0.0);
        break;
      }
      if (centre) break;
    }
    if (centre) break;
  }
  if (!centre) return run.fail("cannot bring the gripper down to the floor here: " + why);

  for (int k = 0; k < kStrokes; ++k) {
    const double s = k % 2 == 0 ? -kHalfStroke : kHalfStroke;
    if (!run.straight(Eigen::Translation3d(Eigen::Vector3d(s * across)) * *centre, "cannot sweep the floor")) break;
  }
  if (run.outcome().ok)
    run.straight(Eigen::Translation3d(0, 0, kLiftAfter) * sim.tip_pose(), "cannot lift the gripper off the floor");
  return come_to_rest(run);
}

bool SweepSkill::apply_ideal(sim::SymbolicState& state) const { return state.robot_at.has_value() && !state.holding; }

}  // namespace saycan::household
