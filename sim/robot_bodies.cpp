#include "sim/robot_bodies.hpp"

namespace saycan::sim {

void set_pose(fcl::CollisionObjectd& object, const Eigen::Isometry3d& pose) {
  object.setTransform(pose.linear(), pose.translation());
  object.computeAABB();
}

RobotBodies::RobotBodies(const RobotModel& model, Geometry geometry) {
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    for (const auto& placed : model.links()[l].collisions) {
      const auto& shape = placed.shape;
      const bool exact = geometry == Geometry::Exact || !shape.hull;
      bodies_.push_back({l, placed.origin, std::make_unique<fcl::CollisionObjectd>(exact ? shape.geometry : shape.hull),
                         exact && shape.hull ? std::make_unique<fcl::CollisionObjectd>(shape.hull) : nullptr});
    }
  }
}

RobotBodies::RobotBodies(const RobotBodies& other) {
  bodies_.reserve(other.bodies_.size());
  for (const auto& b : other.bodies_) {
    bodies_.push_back({b.link, b.origin, std::make_unique<fcl::CollisionObjectd>(*b.object),
                       b.hull ? std::make_unique<fcl::CollisionObjectd>(*b.hull) : nullptr});
  }
}

void RobotBodies::update(const Eigen::Isometry3d& root_pose, const std::vector<Eigen::Isometry3d>& link_poses) {
  for (auto& b : bodies_) {
    const Eigen::Isometry3d pose = root_pose * link_poses[b.link] * b.origin;
    set_pose(*b.object, pose);
    // Only the narrow phase reads the hull's pose; the broad phase goes by the mesh's box.
    if (b.hull) b.hull->setTransform(pose.linear(), pose.translation());
  }
}

}  // namespace saycan::sim
