#include "sim/gripper_reach.hpp"

#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace saycan::sim {

GripperReach gripper_reach(const RobotModel& model, const std::string& gripper_link, const std::string& tool_link) {
  std::vector<Eigen::Isometry3d> poses;
  model.link_transforms(model.neutral_positions(), poses);
  const Eigen::Isometry3d tool_from_root = poses[model.link_index(tool_link)].inverse();

  // A link's geometry is taken from its box in the tool frame, which holds it: its highest
  // point along the tool's z axis, and how far it spreads to either side across x and y.
  Eigen::Vector2d side(0.0, 0.0);
  const auto reach_of = [&](int link) {
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& placed : model.links()[link].collisions) {
      const Eigen::Isometry3d pose = tool_from_root * poses[link] * placed.origin;
      fcl::CollisionObjectd body(placed.shape.geometry, pose.linear(), pose.translation());
      body.computeAABB();
      const auto& box = body.getAABB();
      top = std::max(top, box.max_[2]);
      for (int axis : {0, 1}) side[axis] = std::max({side[axis], box.max_[axis], -box.min_[axis]});
    }
    return top;
  };

  double palm = -std::numeric_limits<double>::infinity();
  double fingers = palm;
  std::vector<std::pair<int, bool>> stack{{model.link_index(gripper_link), false}};  // link, below a moving joint
  while (!stack.empty()) {
    const auto [link, finger] = stack.back();
    stack.pop_back();
    (finger ? fingers : palm) = std::max(finger ? fingers : palm, reach_of(link));
    for (int j : model.links()[link].child_joints) {
      const Joint& joint = model.joints()[j];
      stack.emplace_back(joint.child_link, finger || joint.moves());
    }
  }
  // Parts without geometry cannot touch anything: fingers without it end at the tool frame,
  // and a palm without it leaves the fingers as deep as they go.
  return {std::isfinite(palm) ? -palm : std::numeric_limits<double>::infinity(), std::isfinite(fingers) ? fingers : 0.0,
          side.y(), side.x()};
}

}  // namespace saycan::sim
