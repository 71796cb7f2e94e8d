// Which robot something was made for: the URDF's robot name and the digest of its robot files
// (robot_digest.hpp, mesh paths relative to the URDF, as an SRDF records it). The digest moves
// with the robot's folder to another checkout and changes with any edit of the URDF or of a
// collision mesh. Rollout files and affordance models record it, so that a value function
// learned on one robot is never used to drive another.
#pragma once

#include "sim/robot.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace saycan::sim {

struct RobotIdentity {
  std::string name;
  std::string digest;  // 16 hex digits

  bool operator==(const RobotIdentity&) const = default;
  // "saycan_robot (digest 0123456789abcdef)"
  std::string describe() const;
};

// Reads the URDF and the collision meshes; throws SimError when one cannot be read.
RobotIdentity robot_identity(const Robot& robot);

// {"name": ..., "digest": ...}, and back: none unless `json` is an object holding both as strings.
nlohmann::json robot_identity_json(const RobotIdentity& identity);
std::optional<RobotIdentity> robot_identity_from_json(const nlohmann::json& json);

}  // namespace saycan::sim
