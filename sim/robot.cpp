#include "sim/robot.hpp"

#include "sim/cache_dir.hpp"
#include "sim/json_reader.hpp"
#include "sim/robot_profile_check.hpp"
#include "sim/robot_srdf.hpp"
#include "sim/self_collision_cache.hpp"

#include <cstdlib>

namespace saycan::sim {

RobotProfile RobotProfile::load(const std::filesystem::path& file) {
  const auto json = JsonReader::parse_file(file, kMaxProfileBytes, "a robot profile");
  const JsonReader root(json, file.filename().string());
  // "srdf" and "srdf_when_stale" are read with the robot's SRDF (robot_srdf.hpp).
  root.require_object({"urdf", "srdf", "srdf_when_stale", "affordance", "arm", "gripper", "poses", "base"});
  RobotProfile p;
  p.file = file;
  p.urdf = file.parent_path() / root.at("urdf").string();
  // Whether the model is there is for what loads it to say: only planning needs it.
  if (root.has("affordance")) {
    const auto affordance = root.at("affordance");
    if (affordance.string().empty()) affordance.fail("expected the affordance model's file, relative to the profile");
    p.affordance = (file.parent_path() / affordance.string()).lexically_normal();
  }
  const auto arm = root.at("arm");
  arm.require_object({"base_link", "tip_link"});
  p.arm_base_link = arm.at("base_link").string();
  p.arm_tip_link = arm.at("tip_link").string();
  const auto gripper = root.at("gripper");
  gripper.require_object({"link", "finger_joint", "open", "closed", "max_opening"});
  p.gripper_link = gripper.at("link").string();
  p.finger_joint = gripper.at("finger_joint").string();
  p.gripper_open = gripper.at("open").number();
  p.gripper_closed = gripper.at("closed").number();
  p.gripper_max_opening = gripper.at("max_opening").positive();
  if (root.has("poses")) {
    const auto poses = root.at("poses");
    if (!poses.value().is_object()) poses.fail("expected an object of named arm poses");
    for (const auto& [name, value] : poses.value().items()) p.arm_poses[name] = poses.at(name).numbers();
  }
  if (root.has("base")) {
    const auto base = root.at("base");
    base.require_object({"max_linear_velocity", "max_angular_velocity"});
    if (base.has("max_linear_velocity")) p.base_max_linear_velocity = base.at("max_linear_velocity").positive();
    if (base.has("max_angular_velocity")) p.base_max_angular_velocity = base.at("max_angular_velocity").positive();
  }
  return p;
}

namespace {

// `profile_file` is empty for a profile made in code: its errors then name no file, and its
// cached matrix is keyed without a profile's bytes.
Robot make_robot(RobotProfile profile, const std::filesystem::path& profile_file) {
  Robot r;
  auto model = std::make_shared<RobotModel>(RobotModel::from_urdf_file(profile.urdf));
  r.arm = std::make_shared<KinematicChain>(model, profile.arm_base_link, profile.arm_tip_link);
  const auto srdf = profile_file.empty() ? std::nullopt : read_profile_srdf(profile_file);
  // The profile's own poses win over the SRDF's of the same name: the profile is what is edited.
  if (srdf) profile.arm_poses.merge(arm_poses_of(*srdf, *r.arm));
  check_profile(profile, profile_file, *model, *r.arm);
  r.gripper = gripper_reach(*model, profile.gripper_link, profile.arm_tip_link);
  auto matrix = srdf ? matrix_of(*srdf, profile_file, *model, profile.urdf) : std::nullopt;
  r.self_collision = std::make_shared<SelfCollisionMatrix>(
      matrix ? std::move(*matrix) : cached_self_collision_matrix(*model, profile.urdf, profile_file, cache_dir()));
  r.model = std::move(model);
  r.profile = std::move(profile);
  return r;
}

}  // namespace

Robot Robot::load(const std::filesystem::path& profile_file) {
  try {
    return make_robot(RobotProfile::load(profile_file), profile_file);
  } catch (const SimError& e) {
    throw SimError("robot profile '" + profile_file.string() + "': " + e.what());
  }
}

Robot Robot::from_profile(RobotProfile profile) { return make_robot(std::move(profile), {}); }

const Eigen::VectorXd& Robot::arm_pose(const std::string& name) const {
  auto it = profile.arm_poses.find(name);
  if (it == profile.arm_poses.end()) {
    std::string known;
    for (const auto& [n, q] : profile.arm_poses) known += (known.empty() ? "" : ", ") + n;
    throw SimError("the robot profile has no arm pose '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

std::filesystem::path models_dir() {
  if (const char* env = std::getenv("SAYCAN_MODELS_DIR"); env != nullptr && *env != '\0') return env;
  return SAYCAN_DEFAULT_MODELS_DIR;
}

}  // namespace saycan::sim
