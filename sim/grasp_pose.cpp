#include "sim/grasp_pose.hpp"

#include "sim/motion_bound.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace saycan::sim {

namespace {
constexpr double kSurfaceClearance = 0.007;  // m the fingertips stay above the surface
constexpr double kPalmClearance = 0.005;     // m the palm stays above the object's top
constexpr double kDeepestGrasp = 0.04;       // m below the top: deeper holds no better
}  // namespace

Eigen::Isometry3d top_down_pose(const Eigen::Vector3d& point, double yaw) {
  Eigen::Matrix3d r;
  const Eigen::Vector3d x(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = point;
  return pose;
}

double grasp_width(const SceneObject& object) {
  const auto& d = object.shape.dimensions;
  switch (object.shape.kind) {
    case Shape::Kind::Box: return std::min(d.x(), d.y());
    case Shape::Kind::Cylinder:
    case Shape::Kind::Sphere: return 2.0 * d.x();
    case Shape::Kind::Mesh: break;
  }
  return 2.0 * object.shape.bounding_radius;
}

double grasp_depth(const SceneObject& object, const GripperReach& gripper) {
  const double h = object.height();
  return std::max(0.0, std::min({0.4 * h, kDeepestGrasp, h - gripper.fingertip_extent - kSurfaceClearance,
                                 gripper.palm_clearance - kPalmClearance}));
}

Eigen::Isometry3d top_down_grasp(const SceneObject& object, const Eigen::Isometry3d& pose, double heading,
                                 const GripperReach& gripper) {
  // Fingers close along the tool's y axis, which points at yaw - pi/2: for a box it must lie
  // along the narrow side; round shapes may be taken at any yaw.
  double yaw = heading;
  if (object.shape.kind == Shape::Kind::Box) {
    const Eigen::Vector3d box_x = pose.linear().col(0);
    const double object_yaw = std::atan2(box_x.y(), box_x.x());
    const auto& d = object.shape.dimensions;
    const double narrow = d.x() <= d.y() ? object_yaw : object_yaw + std::numbers::pi / 2;
    const double a = narrow + std::numbers::pi / 2;
    const double b = narrow - std::numbers::pi / 2;
    yaw = std::abs(angle_difference(a, heading)) <= std::abs(angle_difference(b, heading)) ? a : b;
  }
  const Eigen::Vector3d top = pose.translation() + Eigen::Vector3d(0, 0, 0.5 * object.height());
  return top_down_pose(top - Eigen::Vector3d(0, 0, grasp_depth(object, gripper)), yaw);
}

std::vector<double> holding_turns(const SceneObject& object) {
  std::vector<double> turns{0.0, std::numbers::pi};
  if (object.shape.kind != Shape::Kind::Box) turns.insert(turns.end(), {std::numbers::pi / 2, -std::numbers::pi / 2});
  return turns;
}

std::vector<Eigen::Isometry3d> top_down_grasps(const SceneObject& object, const Eigen::Isometry3d& pose, double heading,
                                               const GripperReach& gripper) {
  const Eigen::Isometry3d first = top_down_grasp(object, pose, heading, gripper);
  const Eigen::Vector3d centre = first.translation();
  std::vector<Eigen::Isometry3d> out;
  for (const double turn : holding_turns(object)) {
    out.push_back(Eigen::Translation3d(centre) * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) *
                  Eigen::Translation3d(-centre) * first);
  }
  return out;
}

}  // namespace saycan::sim
