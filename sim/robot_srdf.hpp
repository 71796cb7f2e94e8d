// A robot's SRDF, in the role MoveIt gives it: the self-collision matrix sampled once by
// `saycan robot-setup` rather than on every load, and named arm poses. A profile names it
// ("srdf": "saycan_robot.srdf", beside the profile); it may be one that saycan wrote, which
// records the digest of the URDF and meshes it was sampled from, or a MoveIt configuration's
// own, which records none and is taken as it is.
#pragma once

#include "sim/kinematic_chain.hpp"
#include "sim/robot.hpp"
#include "sim/robot_model.hpp"
#include "sim/self_collision_matrix.hpp"
#include "sim/self_collision_sampling.hpp"
#include "sim/srdf.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace saycan::sim {

// The group that saycan's SRDFs give the arm, as the chain from the profile's arm links.
inline constexpr const char* kArmGroup = "arm";

// What the profile says of its SRDF: the file (resolved against the profile's folder), and
// what a load does when the SRDF is missing or was made from other robot files:
// "srdf_when_stale": "refuse" (the default) or "recompute" (sample the matrix, as without one).
struct SrdfSetting {
  std::filesystem::path file;
  bool recompute_when_stale = false;
};
// None when the profile names no SRDF. Throws SimError naming the profile and the key.
std::optional<SrdfSetting> srdf_setting(const std::filesystem::path& profile_file);

// The SRDF that robot-setup writes: the arm's group, the profile's poses as its states and
// every pair the matrix does not check, with MoveIt's reason for it.
Srdf robot_srdf(const RobotModel& model, const RobotProfile& profile, const KinematicChain& arm,
                const SelfCollisionMatrix& matrix, const std::string& digest);

// Every pair of links with geometry is checked unless the SRDF disables it. Throws SimError
// when the SRDF names a link that the URDF lacks: it was made for another robot.
SelfCollisionMatrix matrix_from_srdf(const Srdf& srdf, const RobotModel& model);

// The states that give each of the arm's joints one value, in the chain's order; the others
// (a hand's "open" and "close") are not arm poses. Throws SimError when such a state names a
// joint that the URDF lacks.
std::map<std::string, Eigen::VectorXd> arm_poses_from_srdf(const Srdf& srdf, const KinematicChain& arm);

// The SRDF a profile names, as a load reads it: the setting, and the SRDF when the file is
// there. None when the profile names no SRDF; throws SimError for one that is not an SRDF.
struct ProfileSrdf {
  SrdfSetting setting;
  std::optional<Srdf> srdf;
};
std::optional<ProfileSrdf> read_profile_srdf(const std::filesystem::path& profile_file);

// Its arm poses (none from a missing file), read before the profile is checked so that its
// `tucked` counts; throws SimError naming the SRDF.
std::map<std::string, Eigen::VectorXd> arm_poses_of(const ProfileSrdf& srdf, const KinematicChain& arm);

// Its matrix, decided after the profile is checked so that a profile's mistake is the error
// that a load shows first. None when the SRDF is missing or was sampled from another `urdf`
// or other meshes than there are now and the profile asks to recompute; without that ask,
// either is refused with a SimError that says to run `saycan robot-setup PROFILE`.
std::optional<SelfCollisionMatrix> matrix_of(const ProfileSrdf& srdf, const std::filesystem::path& profile_file,
                                             const RobotModel& model, const std::filesystem::path& urdf);

// What `saycan robot-setup` writes for a profile: the profile and its URDF loaded and checked
// as a load does, and the matrix sampled afresh over `samples` states. Throws SimError naming
// the profile.
Srdf set_up_robot_srdf(const std::filesystem::path& profile_file, int samples, const SamplingProgress& progress);

}  // namespace saycan::sim
