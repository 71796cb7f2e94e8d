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

  // The highest point along the tool's z axis of a link's geometry, taken from its box in the
  // tool frame, which holds it.
  const auto reach_of = [&](int link) {
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& placed : model.links()[link].collisions) {
      const Eigen::Isometry3d pose = tool_from_root * poses[link] * placed.origin;
      fcl::CollisionObjectd body(placed.shape.geometry, pose.linear(), pose.translation());
      body.computeAABB();
      top = std::max(top, body.getAABB().max_[2]);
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
  return {std::isfinite(palm) ? -palm : std::numeric_limits<double>::infinity(),
          std::isfinite(fingers) ? fingers : 0.0};
}

}  // namespace saycan::sim
