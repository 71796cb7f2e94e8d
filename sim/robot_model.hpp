// The kinematic tree of a robot read from URDF (through urdfdom): links with their collision
// shapes, joints with their limits, and forward kinematics of every link. Joint values live in
// one vector with an entry per moving joint that is not a mimic; a mimic joint follows its
// master. The root link's pose in the world is given from outside (the mobile base).
#pragma once

#include "sim/shape.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::sim {

// A URDF file holds at most this, and its elements nest at most this deep (a robot's URDF
// nests five deep: robot, link, collision, geometry, box).
inline constexpr std::uint64_t kMaxUrdfBytes = std::uint64_t{16} << 20;
inline constexpr std::size_t kMaxUrdfDepth = 64;

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  // Continuous joints get [-pi, pi], the interval planners sample; their values may wrap.
  double lower = 0.0;
  double upper = 0.0;
  double max_velocity = 0.0;
  int variable = -1;  // index in the joint-value vector; -1 for fixed and mimic joints
  int mimic_of = -1;  // joint index of the master
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;

  bool moves() const { return type != JointType::Fixed; }
};

struct Link {
  std::string name;
  int parent_joint = -1;
  std::vector<int> child_joints;
  std::vector<PlacedShape> collisions;
};

class RobotModel {
 public:
  // Both throw SimError naming the file and the element at fault. Relative mesh paths and
  // package:// URIs are resolved against `base_dir` (the URDF's folder for files).
  static RobotModel from_urdf_file(const std::filesystem::path& path);
  static RobotModel from_urdf_string(const std::string& xml, const std::filesystem::path& base_dir);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  int root_link() const { return root_; }

  int find_link(std::string_view name) const;    // -1 when absent
  int find_joint(std::string_view name) const;   // -1 when absent
  int link_index(std::string_view name) const;   // throws SimError naming the link
  int joint_index(std::string_view name) const;  // throws SimError naming the joint

  // Variables come in the order of their joints' names, not along the tree: the arm's are not
  // contiguous. Go through Joint::variable, or a KinematicChain's extract() and insert().
  int variable_count() const { return static_cast<int>(variable_joints_.size()); }
  // The joint index behind each entry of the joint-value vector.
  const std::vector<int>& variable_joints() const { return variable_joints_; }
  // Zero where it lies within the limits, else the nearer limit.
  Eigen::VectorXd neutral_positions() const;

  double joint_value(int joint, const Eigen::VectorXd& q) const;
  // The child link's pose in the parent link's frame for a joint at `value`.
  Eigen::Isometry3d joint_transform(int joint, double value) const;
  // Poses of every link relative to the root link, indexed like links().
  void link_transforms(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const;
  // True when `ancestor` lies on the path from the root to `link` (or is `link`).
  bool is_ancestor(int ancestor, int link) const;

 private:
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> variable_joints_;
  std::vector<int> fk_order_;  // joints, every parent before its children
  int root_ = -1;
};

}  // namespace saycan::sim
