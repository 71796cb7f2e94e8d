// What a skill's ideal effect needs to know of the scene beyond the symbolic state: which
// places are locations and which drawer belongs to which location.
#pragma once

#include "sim/scene.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>

namespace saycan::skills {

struct KitchenLayout {
  std::set<std::string> locations;
  std::map<std::string, std::string> drawer_location;  // drawer -> its location
  std::map<std::string, std::string> location_drawer;  // location -> its drawer

  static KitchenLayout of(const sim::Scene& scene);
  // The location where something at `place` is worked on: a drawer's is its location's.
  std::optional<std::string> location_of(const std::string& place) const;
};

}  // namespace saycan::skills
