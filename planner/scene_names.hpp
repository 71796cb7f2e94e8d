// The names a benchmark may use, from the scene: objects, categories, locations, drawers and
// places. Each check reads one JSON value and fails naming it, with the names it could be.
#pragma once

#include "sim/json_reader.hpp"
#include "sim/scene.hpp"

#include <map>
#include <string>
#include <vector>

namespace saycan::planner {

struct SceneNames {
  explicit SceneNames(const sim::Scene& scene);

  std::string object(const sim::JsonReader& j) const;
  std::string location(const sim::JsonReader& j) const;
  std::string place(const sim::JsonReader& j) const;                         // a location, a drawer or "gripper"
  const std::vector<std::string>& category(const sim::JsonReader& j) const;  // its objects
  // The scene's one drawer, for {"drawer": "open"}; fails at `j` when it has none or several.
  std::string drawer(const sim::JsonReader& j) const;
  // "open" or "closed".
  static bool drawer_open(const sim::JsonReader& j);

  static std::string listed(const std::vector<std::string>& names);

  std::vector<std::string> objects, categories, locations, drawers, places;
  std::map<std::string, std::vector<std::string>> members;  // category -> objects
};

}  // namespace saycan::planner
