#include "sim/robot_bodies.hpp"

namespace saycan::sim {

void set_pose(fcl::CollisionObjectd& object, const Eigen::Isometry3d& pose) {
  object.setTransform(pose.linear(), pose.translation());
  object.computeAABB();
}

RobotBodies::RobotBodies(const RobotModel& model) {
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l) {
    for (const auto& placed : model.links()[l].collisions) {
      bodies_.push_back({l, placed.origin, std::make_unique<fcl::CollisionObjectd>(placed.shape.geometry)});
    }
  }
}

RobotBodies::RobotBodies(const RobotBodies& other) {
  bodies_.reserve(other.bodies_.size());
  for (const auto& b : other.bodies_) {
    bodies_.push_back({b.link, b.origin, std::make_unique<fcl::CollisionObjectd>(*b.object)});
  }
}

void RobotBodies::update(const Eigen::Isometry3d& root_pose, const std::vector<Eigen::Isometry3d>& link_poses) {
  for (auto& b : bodies_) set_pose(*b.object, root_pose * link_poses[b.link] * b.origin);
}

}  // namespace saycan::sim
