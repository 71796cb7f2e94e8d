// The service's messages as the client commands print them with --json.
#pragma once

#include "service/messages.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace saycan::service {

// {"request_id", "robot_id", "state", "step", "message", "instruction"}
nlohmann::json to_json(const Status& status);
// {"request_id", "robot_id", "mode", "step": planner::to_json(StepRecord) without "base"}
nlohmann::json to_json(const ScoreTable& table);
// {"robot_id", "skills": [{"text", "family", "origin"}]}
nlohmann::json to_json(const SkillList& skills);
// {"robot_id", "robot_at", "holding", "drawer", "objects", "base": [x, y, theta]}, as `saycan world`
nlohmann::json to_json(const World& world);

// Text from the wire need not be valid UTF-8: what is not is replaced, never a failure. An
// indent of -1 is one line, as the run log and `serve --json` write.
std::string dumped(const nlohmann::json& j, int indent = 2);

}  // namespace saycan::service
