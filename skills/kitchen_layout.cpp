#include "skills/kitchen_layout.hpp"

namespace saycan::skills {

KitchenLayout KitchenLayout::of(const sim::Scene& scene) {
  KitchenLayout k;
  for (const auto& l : scene.locations()) k.locations.insert(l.name);
  for (const auto& d : scene.drawers()) {
    k.drawer_location[d.name] = d.location;
    k.location_drawer[d.location] = d.name;
  }
  return k;
}

std::optional<std::string> KitchenLayout::location_of(const std::string& place) const {
  if (auto it = drawer_location.find(place); it != drawer_location.end()) return it->second;
  if (locations.count(place)) return place;
  return std::nullopt;
}

}  // namespace saycan::skills
