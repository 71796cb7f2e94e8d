// The FCL collision objects of a robot's links: one per <collision> element, posed from the
// link transforms. Geometry is shared with the model; the objects (poses, AABBs) are owned,
// so that each collision world, and each thread, has its own. Made of the exact shapes, or of
// each mesh's convex hull in its place (the geometry the planning loop checks).
#pragma once

#include "sim/robot_model.hpp"

#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

namespace saycan::sim {

class RobotBodies {
 public:
  struct Body {
    int link = -1;
    Eigen::Isometry3d origin;  // in the link frame
    std::unique_ptr<fcl::CollisionObjectd> object;
    // The exact bodies of meshes also carry the mesh's hull, posed with them: a pair whose
    // hulls do not meet cannot have meshes that meet, so the exact check skips their BVHs.
    std::unique_ptr<fcl::CollisionObjectd> hull;
  };

  enum class Geometry { Exact, Hulls };

  explicit RobotBodies(const RobotModel& model, Geometry geometry = Geometry::Exact);
  RobotBodies(const RobotBodies& other);
  RobotBodies& operator=(const RobotBodies&) = delete;

  // `root_pose` places the root link in the world; `link_poses` are relative to the root.
  void update(const Eigen::Isometry3d& root_pose, const std::vector<Eigen::Isometry3d>& link_poses);

  const std::vector<Body>& bodies() const { return bodies_; }
  std::vector<Body>& bodies() { return bodies_; }

 private:
  std::vector<Body> bodies_;
};

void set_pose(fcl::CollisionObjectd& object, const Eigen::Isometry3d& pose);

}  // namespace saycan::sim
