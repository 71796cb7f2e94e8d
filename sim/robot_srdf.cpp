#include "sim/robot_srdf.hpp"

#include "sim/error.hpp"
#include "sim/json_reader.hpp"
#include "sim/robot_digest.hpp"
#include "sim/robot_profile_check.hpp"

#include <algorithm>
#include <memory>
#include <system_error>
#include <utility>

namespace saycan::sim {
namespace {

using Reason = SelfCollisionMatrix::Reason;

const char* srdf_reason(Reason reason) {
  switch (reason) {
    case Reason::Adjacent: return "Adjacent";
    case Reason::Always: return "Always";
    default: return "Never";
  }
}

// The matrix keeps only whether a pair is checked, and why as far as its reasons go: MoveIt's
// "Default" (in contact in the default pose) is nearest to always in contact; any other
// reason ("User", one of a tool's own) stands for a pair that needs no checking.
Reason reason_of(const std::string& srdf_reason) {
  if (srdf_reason == "Adjacent") return Reason::Adjacent;
  if (srdf_reason == "Always" || srdf_reason == "Default") return Reason::Always;
  return Reason::Never;
}

std::string setup_hint(const std::filesystem::path& profile_file, const char* make) {
  return "run `saycan robot-setup " + profile_file.string() + "` to " + make +
         " it, or set \"srdf_when_stale\": \"recompute\" in the profile to sample the matrix on every load";
}

}  // namespace

std::optional<SrdfSetting> srdf_setting(const std::filesystem::path& profile_file) {
  // The profile was read whole a moment ago (RobotProfile::load), which checked every key.
  const auto json = JsonReader::parse_file(profile_file, kMaxProfileBytes, "a robot profile");
  const JsonReader root(json, profile_file.filename().string());
  if (!root.has("srdf")) {
    if (root.has("srdf_when_stale")) root.at("srdf_when_stale").fail("given without \"srdf\"");
    return std::nullopt;
  }
  SrdfSetting setting;
  setting.file = profile_file.parent_path() / root.at("srdf").string();
  if (root.has("srdf_when_stale")) {
    const auto when = root.at("srdf_when_stale");
    const std::string value = when.string();
    if (value != "refuse" && value != "recompute") when.fail("'" + value + "' is neither \"refuse\" nor \"recompute\"");
    setting.recompute_when_stale = value == "recompute";
  }
  return setting;
}

Srdf robot_srdf(const RobotModel& model, const RobotProfile& profile, const KinematicChain& arm,
                const SelfCollisionMatrix& matrix, const std::string& digest) {
  Srdf srdf;
  srdf.robot_name = model.name();
  srdf.digest = digest;
  srdf.chains.push_back({kArmGroup, profile.arm_base_link, profile.arm_tip_link});
  for (const auto& [name, q] : profile.arm_poses) {
    Srdf::GroupState state{name, kArmGroup, {}};
    for (int i = 0; i < arm.dof() && i < q.size(); ++i)
      state.joints.push_back({model.joints()[arm.joints()[i]].name, {q[i]}});
    srdf.states.push_back(std::move(state));
  }
  const auto& links = model.links();
  for (const auto& p : matrix.pairs()) {
    if (p.reason == Reason::Enabled) continue;
    srdf.disabled.push_back({links[p.first].name, links[p.second].name, srdf_reason(p.reason)});
  }
  return srdf;
}

SelfCollisionMatrix matrix_from_srdf(const Srdf& srdf, const RobotModel& model) {
  const int n = static_cast<int>(model.links().size());
  // [link][link] of what the SRDF disables; the first mention of a pair gives its reason.
  std::vector<std::vector<std::optional<Reason>>> disabled(n, std::vector<std::optional<Reason>>(n));
  auto link = [&](const std::string& name) {
    const int l = model.find_link(name);
    if (l < 0) throw SimError("disable_collisions names link '" + name + "', which the URDF does not have");
    return l;
  };
  for (const auto& d : srdf.disabled) {
    const int a = link(d.link1), b = link(d.link2);
    if (a == b || disabled[a][b]) continue;
    disabled[a][b] = disabled[b][a] = reason_of(d.reason);
  }
  // The pairs in compute()'s order, so that a matrix read back compares pair by pair.
  std::vector<SelfCollisionMatrix::Pair> pairs;
  for (int a = 0; a < n; ++a) {
    if (model.links()[a].collisions.empty()) continue;
    for (int b = a + 1; b < n; ++b) {
      if (model.links()[b].collisions.empty()) continue;
      pairs.push_back({a, b, disabled[a][b].value_or(Reason::Enabled)});
    }
  }
  return SelfCollisionMatrix::from_pairs(n, std::move(pairs));
}

std::map<std::string, Eigen::VectorXd> arm_poses_from_srdf(const Srdf& srdf, const KinematicChain& arm) {
  const RobotModel& model = arm.model();
  std::map<std::string, Eigen::VectorXd> poses;
  for (const auto& state : srdf.states) {
    Eigen::VectorXd q(arm.dof());
    std::vector<char> given(arm.dof(), 0);
    for (const auto& j : state.joints) {
      const int joint = model.find_joint(j.joint);
      if (joint < 0) {
        throw SimError("group_state '" + state.name + "' names joint '" + j.joint + "', which the URDF does not have");
      }
      for (int i = 0; i < arm.dof(); ++i) {
        if (arm.joints()[i] != joint || j.values.size() != 1) continue;
        q[i] = j.values[0];
        given[i] = 1;
      }
    }
    if (std::find(given.begin(), given.end(), 0) == given.end() && !poses.count(state.name)) poses[state.name] = q;
  }
  return poses;
}

std::optional<ProfileSrdf> read_profile_srdf(const std::filesystem::path& profile_file) {
  auto setting = srdf_setting(profile_file);
  if (!setting) return std::nullopt;
  ProfileSrdf out{std::move(*setting), std::nullopt};
  std::error_code ec;
  if (!std::filesystem::exists(out.setting.file, ec)) return out;
  try {
    out.srdf = Srdf::load(out.setting.file);  // its errors name the file
  } catch (const SimError& e) {
    throw SimError(std::string("srdf: ") + e.what());
  }
  return out;
}

std::map<std::string, Eigen::VectorXd> arm_poses_of(const ProfileSrdf& srdf, const KinematicChain& arm) {
  if (!srdf.srdf) return {};
  try {
    return arm_poses_from_srdf(*srdf.srdf, arm);
  } catch (const SimError& e) {
    throw SimError("srdf: " + srdf.setting.file.string() + ": " + e.what());
  }
}

std::optional<SelfCollisionMatrix> matrix_of(const ProfileSrdf& srdf, const std::filesystem::path& profile_file,
                                             const RobotModel& model, const std::filesystem::path& urdf) {
  const std::string file = srdf.setting.file.string();
  if (!srdf.srdf) {
    if (srdf.setting.recompute_when_stale) return std::nullopt;
    throw SimError("srdf: " + file + " does not exist; " + setup_hint(profile_file, "make"));
  }
  // A MoveIt configuration's own SRDF records no digest: its user vouches for it.
  const std::string& made_from = srdf.srdf->digest;
  const std::string now = made_from.empty() ? std::string() : robot_files_digest(model, urdf);
  if (made_from != now) {
    if (srdf.setting.recompute_when_stale) return std::nullopt;
    throw SimError("srdf: " + file + " is stale: it was sampled from another " + urdf.filename().string() +
                   " or other meshes than there are now (digest " + made_from + ", now " + now + "); " +
                   setup_hint(profile_file, "remake"));
  }
  try {
    return matrix_from_srdf(*srdf.srdf, model);
  } catch (const SimError& e) {
    throw SimError("srdf: " + file + ": " + e.what());
  }
}

Srdf set_up_robot_srdf(const std::filesystem::path& profile_file, int samples, const SamplingProgress& progress) {
  try {
    const RobotProfile profile = RobotProfile::load(profile_file);
    const auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(profile.urdf));
    const KinematicChain arm(model, profile.arm_base_link, profile.arm_tip_link);
    check_profile(profile, profile_file, *model, arm);
    const auto matrix = sample_self_collision_matrix(*model, samples, kSelfCollisionSeed, progress);
    return robot_srdf(*model, profile, arm, matrix, robot_files_digest(*model, profile.urdf));
  } catch (const SimError& e) {
    throw SimError("robot profile '" + profile_file.string() + "': " + e.what());
  }
}

}  // namespace saycan::sim
