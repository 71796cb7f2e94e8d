#include "skills/pick_skill.hpp"

#include "sim/grasp_pose.hpp"
#include "skills/execution.hpp"
#include "skills/skill_family.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

namespace saycan::skills {
namespace {

constexpr double kHopelessReach = 1.2;        // m: beyond this nothing is tried from where the robot stands
constexpr double kRepositionDistance = 0.05;  // m: standing nearer than this to face the object is no move

// Another arm configuration, or the fingers along the other axis, may go straight down where
// the first grasp cannot. The grasp reached, or nullopt with the first failure in `failure`.
std::optional<Eigen::Isometry3d> reach_grasp(sim::Kitchen& kitchen, const sim::SceneObject& object,
                                             const Eigen::Isometry3d& pose, std::string& failure) {
  auto& sim = kitchen.sim();
  for (const Eigen::Isometry3d& g :
       sim::top_down_grasps(object, pose, sim.state().base.theta, kitchen.robot().gripper)) {
    const auto approach = sim.approach_from_above(g, kApproachDistance);
    if (!approach.above.ok) {
      if (failure.empty()) failure = "cannot bring the gripper above the " + object.name + ": " + approach.above.reason;
      continue;
    }
    if (!approach.down.ok) {
      if (failure.empty()) failure = "cannot reach down to the " + object.name + ": " + approach.down.reason;
      continue;
    }
    return g;
  }
  return std::nullopt;
}

}  // namespace

double horizontal_reach(sim::Kitchen& kitchen, const Eigen::Vector3d& point) {
  auto& world = kitchen.world();
  world.pose(kitchen.sim().state());
  const Eigen::Vector3d shoulder = world.link_poses_world()[kitchen.robot().arm->base_link()].translation();
  return (point - shoulder).head<2>().norm();
}

std::string place_phrase(const std::string& place) {
  if (place == "user") return "with the user";
  if (place == "gripper") return "in the gripper";
  if (place == "floor") return "on the floor";
  if (place == "trash can" || place == "drawer") return "in the " + place;
  return "at the " + place;
}

PickSkill::PickSkill(const sim::SceneObject& object, KitchenLayout layout)
    : Skill("pick up the " + object.name, {family::kPick, attributes_of(object), std::nullopt}),
      object_(object.name),
      layout_(std::move(layout)) {}

SkillOutcome PickSkill::execute(sim::Kitchen& kitchen) const {
  Execution run(kitchen);
  auto& sim = kitchen.sim();
  if (const auto& held = sim.held()) return run.refuse("the gripper already holds the " + *held);
  const std::string place = kitchen.place_of(object_);
  // The arm would only push against the front of a closed drawer: the symbolic state says so
  // before any motion, as the ideal effect does.
  const auto& drawers = kitchen.scene().drawers();
  if (std::any_of(drawers.begin(), drawers.end(), [&](const sim::Drawer& d) { return d.name == place; }) &&
      !kitchen.drawer_open(place))
    return run.refuse("the " + object_ + " is in the closed " + place);
  if (!kitchen.world().has_obstacle(object_))
    return run.refuse("the " + object_ + " is not here (it is " + place_phrase(place) + ")");
  const auto& object = kitchen.scene().object(object_);
  const double width = sim::grasp_width(object);
  if (const double opening = kitchen.robot().profile.gripper_max_opening; width > opening) {
    std::ostringstream why;
    why << "cannot grasp the " << object_ << ": " << std::fixed << std::setprecision(3) << width
        << " m wide, the gripper opens to " << opening << " m";
    return run.refuse(why.str());
  }
  const Eigen::Isometry3d pose = kitchen.object_pose(object_);
  // Where the robot would stand to face the object, when it stands at the object's location:
  // a pick that this arm cannot make from here is tried once more from there.
  std::optional<sim::BasePose> before_it;
  if (const auto here = kitchen.robot_location(); here && *here == place) {
    const auto& location = kitchen.scene().location(*here);
    const auto& base = sim.state().base;
    const sim::BasePose stand = kitchen.scene().approach_pose(location, pose.translation().head<2>());
    if (location.surface && std::hypot(stand.x - base.x, stand.y - base.y) > kRepositionDistance) before_it = stand;
  }
  double reach = horizontal_reach(kitchen, pose.translation());
  if (reach > kHopelessReach && !before_it) {
    std::ostringstream why;
    why << "the " << object_ << " is not within reach (it is " << place_phrase(place) << ", " << std::fixed
        << std::setprecision(1) << reach << " m away)";
    return run.fail(why.str());
  }

  std::string failure;
  std::optional<Eigen::Isometry3d> grasp;
  if (reach <= kHopelessReach) grasp = reach_grasp(kitchen, object, pose, failure);
  if (!grasp && before_it) {
    if (!run.tuck("cannot tuck the arm") || !run.navigate(*before_it, "cannot move along the " + place)) {
      run.recover();
      return run.outcome();
    }
    reach = horizontal_reach(kitchen, pose.translation());
    failure.clear();
    grasp = reach_grasp(kitchen, object, pose, failure);
  }
  if (!grasp) {
    run.fail(failure);
    run.recover();
    return run.outcome();
  }
  const Eigen::Isometry3d above = Eigen::Translation3d(0, 0, kApproachDistance) * *grasp;
  if (kitchen.noise.enabled) {
    const auto& n = kitchen.noise;
    const double p = n.slip_base + n.slip_per_width * width + n.slip_per_reach * std::max(0.0, reach - 0.4);
    if (std::uniform_real_distribution<double>(0.0, 1.0)(kitchen.rng()) < p) {
      run.fail("the " + object_ + " slipped from the gripper");
      run.straight(above, "cannot lift the gripper");
      run.recover();
      return run.outcome();
    }
  }
  sim.grasp(object_);
  if (!run.straight(above, "cannot lift the " + object_)) {
    sim.release();
    kitchen.settle(object_);
    run.recover();
    return run.outcome();
  }
  run.tuck("cannot carry the " + object_);
  return run.outcome();
}

bool PickSkill::apply_ideal(sim::SymbolicState& state) const {
  if (state.holding) return false;
  const auto it = state.objects.find(object_);
  if (it == state.objects.end()) return false;
  const auto location = layout_.location_of(it->second);
  if (!location || state.robot_at != *location) return false;
  if (auto d = state.drawers_open.find(it->second); d != state.drawers_open.end() && !d->second) return false;
  state.holding = object_;
  it->second = "gripper";
  return true;
}

}  // namespace saycan::skills
