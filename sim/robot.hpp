// A robot ready to simulate: the URDF model, its self-collision matrix, the arm chain, and
// the profile that says what URDF cannot (which links bound the arm, the gripper, named arm
// poses, the base's speed limits). A profile is a small JSON file beside the URDF, the way an
// SRDF accompanies a URDF in MoveIt.
#pragma once

#include "sim/gripper_reach.hpp"
#include "sim/kinematic_chain.hpp"
#include "sim/robot_model.hpp"
#include "sim/self_collision_matrix.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace saycan::sim {

// A robot profile holds at most this; the shipped one is half a kilobyte.
inline constexpr std::uint64_t kMaxProfileBytes = std::uint64_t{1} << 20;

struct RobotProfile {
  std::filesystem::path file;  // the profile's own; empty for a profile made in code
  std::filesystem::path urdf;
  std::string arm_base_link;
  std::string arm_tip_link;
  std::string gripper_link;
  std::string finger_joint;
  double gripper_open = 0.0;
  double gripper_closed = 0.0;
  double gripper_max_opening = 0.0;                  // m between the open fingers: the widest graspable object
  std::map<std::string, Eigen::VectorXd> arm_poses;  // chain-ordered joint values
  double base_max_linear_velocity = 0.5;             // m/s
  double base_max_angular_velocity = 1.0;            // rad/s
  // The affordance model trained for this robot (tools/affordance/make_model.sh --robot);
  // empty when the profile names none.
  std::filesystem::path affordance;

  // Throws SimError naming the file and entry; the URDF and affordance paths are resolved
  // against the file's folder.
  // What the profile says about the URDF is checked when the robot is made from it.
  static RobotProfile load(const std::filesystem::path& file);
};

struct Robot {
  RobotProfile profile;
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const SelfCollisionMatrix> self_collision;
  std::shared_ptr<const KinematicChain> arm;
  GripperReach gripper;  // what the hand's geometry allows a grasp

  // Both check the profile against the URDF (robot_profile_check.hpp). load reads the matrix from the SRDF
  // that the profile names (robot_srdf.hpp); else both take it from the cache (self_collision_cache.hpp).
  static Robot load(const std::filesystem::path& profile_file);
  static Robot from_profile(RobotProfile profile);

  // The arm pose by name (e.g. "tucked"); throws SimError listing the known names.
  const Eigen::VectorXd& arm_pose(const std::string& name) const;
};

// Where models/ is: $SAYCAN_MODELS_DIR, else the source tree's models/ the build was made from.
std::filesystem::path models_dir();

}  // namespace saycan::sim
