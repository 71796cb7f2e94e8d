#include "empty_trash_can_skill.hpp"

#include "come_to_rest.hpp"
#include "sim/grasp_pose.hpp"
#include "skills/execution.hpp"
#include "stance.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <vector>

namespace saycan::household {
namespace {

constexpr double kAboveRim = 0.01;  // m between the tool and the rim's top when it takes hold
constexpr double kApproach = 0.08;  // m above that, where the approach starts
constexpr double kLift = 0.04;      // m the can is lifted before it tips
constexpr double kTip = 0.5;        // rad the can tips: its mouth turns away from the robot and down

}  // namespace

EmptyTrashCanSkill::EmptyTrashCanSkill(const sim::Location& location, const sim::Furniture& can)
    : Skill("empty the " + location.name, {"empty", std::nullopt, skills::attributes_of(location)}),
      location_(location.name),
      can_(can.name),
      centre_(can.shapes.front().origin.translation()),
      radius_(can.shapes.front().shape.dimensions.x()),
      height_(can.shapes.front().shape.dimensions.y()) {}

skills::SkillOutcome EmptyTrashCanSkill::execute(sim::Kitchen& kitchen) const {
  skills::Execution run(kitchen);
  auto& sim = kitchen.sim();
  if (const auto why = not_at(kitchen, location_)) return run.refuse(*why);
  if (sim.held())
    return run.refuse("the gripper must be empty to take hold of the " + can_ + " (it holds the " + *sim.held() + ")");
  std::vector<std::string> contents;
  for (const auto& o : kitchen.scene().objects()) {
    if (kitchen.place_of(o.name) == location_) contents.push_back(o.name);
  }
  if (contents.empty()) return run.refuse("the " + location_ + " is already empty");

  // The rim's top nearest the arm, the fingers closing across the wall (the tool's x along it).
  auto& world = kitchen.world();
  world.pose(sim.state());
  const Eigen::Vector2d shoulder = world.link_poses_world()[kitchen.robot().arm->base_link()].translation().head<2>();
  const Eigen::Vector2d towards = (shoulder - centre_.head<2>()).normalized();
  const Eigen::Vector2d rim = centre_.head<2>() + radius_ * towards;
  const double top = centre_.z() + 0.5 * height_;
  const Eigen::Isometry3d hold = sim::top_down_pose(Eigen::Vector3d(rim.x(), rim.y(), top + kAboveRim),
                                                    std::atan2(towards.y(), towards.x()) + 0.5 * std::numbers::pi);
  const Eigen::Isometry3d above = Eigen::Translation3d(0, 0, kApproach) * hold;
  if (!run.reach(above, "cannot reach above the " + can_ + "'s rim") ||
      !run.straight(hold, "cannot bring the gripper to the " + can_ + "'s rim")) {
    return come_to_rest(run);
  }

  // Tipped about the tangent of the rim where it is held: the bottom swings away from the
  // robot, the mouth turns away and down.
  sim.grasp(can_);
  const Eigen::Isometry3d lifted = Eigen::Translation3d(0, 0, kLift) * hold;
  const Eigen::Vector3d pivot = lifted.translation();
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(towards.x(), towards.y(), 0.0));
  const Eigen::Isometry3d tipped =
      Eigen::Translation3d(pivot) * Eigen::AngleAxisd(kTip, axis) * Eigen::Translation3d(-pivot) * lifted;
  const bool emptied = run.straight(lifted, "cannot lift the " + can_) &&
                       run.straight(tipped, "cannot tip the " + can_) &&
                       run.straight(lifted, "cannot bring the " + can_ + " upright");
  // Set down where it stood, even after a failure: the can must not stay in the gripper.
  run.straight(hold, "cannot set the " + can_ + " down");
  sim.release();
  run.straight(above, "cannot take the gripper off the " + can_ + "'s rim");
  if (emptied) {
    for (const auto& o : contents) kitchen.send_away(o, kTakenOut);
  }
  return come_to_rest(run);
}

bool EmptyTrashCanSkill::apply_ideal(sim::SymbolicState& state) const {
  if (state.robot_at != location_ || state.holding) return false;
  bool any = false;
  for (auto& [object, place] : state.objects) {
    if (place != location_) continue;
    place = kTakenOut;
    any = true;
  }
  return any;
}

}  // namespace saycan::household
