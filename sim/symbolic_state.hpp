// The symbolic view of the kitchen that skills, the planner and benchmarks reason over:
// where the robot is, what it holds, where each object is, whether each drawer is open. It
// is derived from the geometry (see Kitchen::symbolic), never kept on its own.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>

namespace saycan::sim {

struct SymbolicState {
  std::optional<std::string> robot_at;         // a location, or none when between them
  std::optional<std::string> holding;          // the object in the gripper
  std::map<std::string, std::string> objects;  // object -> place: a location, "drawer", "gripper", ...
  std::map<std::string, bool> drawers_open;    // drawer -> open

  bool operator==(const SymbolicState&) const = default;
  // {"robot_at", "holding", "drawer": "open"|"closed" (one per drawer, by its name), "objects"}
  nlohmann::json to_json() const;
};

}  // namespace saycan::sim
