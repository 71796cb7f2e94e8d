#include "dashboard/world_layout.hpp"

#include <cmath>

namespace saycan::dashboard {
namespace {

constexpr double kRowSpacing = 0.12;  // m between objects moved to the same place

const sim::Drawer* drawer_named(const sim::Scene& scene, const std::string& name) {
  for (const auto& d : scene.drawers()) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

const sim::Location* location_named(const sim::Scene& scene, const std::string& name) {
  for (const auto& l : scene.locations()) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

}  // namespace

planner::KitchenLayout world_layout(const sim::Scene& scene, const sim::SymbolicState& state,
                                    const sim::BasePose& base) {
  planner::KitchenLayout layout;
  for (const auto& d : scene.drawers()) {
    const auto it = state.drawers_open.find(d.name);
    layout.drawer_openings[d.name] = it != state.drawers_open.end() && it->second ? d.travel : 0.0;
  }
  std::map<std::string, int> moved_to;  // how many objects already drawn in a row at a place
  for (const auto& o : scene.objects()) {
    const auto it = state.objects.find(o.name);
    if (it == state.objects.end()) continue;
    const std::string& place = it->second;
    Eigen::Vector2d xy;
    if (place == o.place) {
      xy = o.pose.translation().head<2>();
    } else if (place == "gripper") {
      xy = Eigen::Vector2d(base.x + 0.35 * std::cos(base.theta), base.y + 0.35 * std::sin(base.theta));
    } else if (const auto* d = drawer_named(scene, place)) {
      const Eigen::Vector2d centre =
          0.5 * (d->interior.min + d->interior.max) + (d->axis * layout.drawer_openings[d->name]).head<2>();
      xy = centre + Eigen::Vector2d(0.0, kRowSpacing * moved_to[place]++);
    } else if (const auto* l = location_named(scene, place); l != nullptr && l->surface) {
      xy = 0.5 * (l->surface->min + l->surface->max) + Eigen::Vector2d(kRowSpacing * moved_to[place]++, 0.0);
    } else {
      continue;  // handed over, thrown away, or a place this scene lacks
    }
    layout.objects.push_back({o.name, o.category, place, xy});
  }
  return layout;
}

}  // namespace saycan::dashboard
