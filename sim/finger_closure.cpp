#include "sim/finger_closure.hpp"

namespace saycan::sim {
namespace {

// Halvings of the interval between open and closed: 2^-20 of the shipped gripper's travel
// is 43 nm, far inside any tolerance a later check or a real gripper has; each halving is a
// collision query, and every grasp pays them.
constexpr int kBisections = 20;

}  // namespace

std::vector<std::vector<int>> finger_sides(const RobotModel& model, int finger_joint) {
  std::vector<int> roots{model.joints()[finger_joint].child_link};
  for (const auto& joint : model.joints()) {
    if (joint.mimic_of == finger_joint) roots.push_back(joint.child_link);
  }
  std::vector<std::vector<int>> sides;
  for (int root : roots) {
    auto& side = sides.emplace_back();
    for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
      if (model.is_ancestor(root, l)) side.push_back(l);
    }
  }
  return sides;
}

std::vector<int> finger_links(const RobotModel& model, int finger_joint) {
  std::vector<int> links;
  for (const auto& side : finger_sides(model, finger_joint)) links.insert(links.end(), side.begin(), side.end());
  return links;
}

double finger_value_closed_on_held(CollisionWorld& world, const Robot& robot, RobotState state) {
  const RobotModel& model = *robot.model;
  const int joint = model.joint_index(robot.profile.finger_joint);
  const int variable = model.joints()[joint].variable;
  const std::vector<int> fingers = finger_links(model, joint);
  const auto touches = [&](double value) {
    state.q[variable] = value;
    return world.held_touches(fingers, state);
  };
  double free = robot.profile.gripper_open;
  double blocked = robot.profile.gripper_closed;
  if (!touches(blocked)) return blocked;
  if (touches(free)) return free;
  // Closing moves each finger one way, so contact, once made, holds for the rest of the way.
  for (int i = 0; i < kBisections; ++i) {
    const double middle = 0.5 * (free + blocked);
    (touches(middle) ? blocked : free) = middle;
  }
  return free;
}

}  // namespace saycan::sim
