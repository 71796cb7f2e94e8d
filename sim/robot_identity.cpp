#include "sim/robot_identity.hpp"

#include "sim/robot_digest.hpp"

namespace saycan::sim {

std::string RobotIdentity::describe() const { return name + " (digest " + digest + ")"; }

RobotIdentity robot_identity(const Robot& robot) {
  return {robot.model->name(), robot_files_digest(*robot.model, robot.profile.urdf)};
}

nlohmann::json robot_identity_json(const RobotIdentity& identity) {
  return {{"name", identity.name}, {"digest", identity.digest}};
}

std::optional<RobotIdentity> robot_identity_from_json(const nlohmann::json& json) {
  if (!json.is_object()) return std::nullopt;
  const auto name = json.find("name"), digest = json.find("digest");
  if (name == json.end() || digest == json.end() || !name->is_string() || !digest->is_string()) return std::nullopt;
  return RobotIdentity{name->get<std::string>(), digest->get<std::string>()};
}

}  // namespace saycan::sim
