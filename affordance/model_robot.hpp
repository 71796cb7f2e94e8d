// The robot an affordance model was trained for, which its metadata records as "robot":
// {"name", "digest"} (sim/robot_identity.hpp), taken from the rollouts it was trained on. A
// model drives that robot only: another arm reaches, grasps and collides elsewhere, so its
// values would be confident and wrong.
#pragma once

#include "sim/robot_identity.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace saycan::affordance {

// The metadata's key for it.
inline constexpr const char* kModelRobotKey = "robot";

// None when the metadata (JSON text) records no robot, as models made before they recorded one.
std::optional<sim::RobotIdentity> model_robot(const std::string& metadata);

// Throws ModelFileError naming `file`, when its `metadata` records another robot than `robot`
// or none, with both robots and how to make the model `robot` needs; `profile` is the robot's
// profile file, which that command takes.
void require_model_robot(const std::filesystem::path& file, const std::string& metadata,
                         const sim::RobotIdentity& robot, const std::filesystem::path& profile);

}  // namespace saycan::affordance
