#include "planner/scene_names.hpp"

#include <algorithm>

namespace saycan::planner {
namespace {

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

SceneNames::SceneNames(const sim::Scene& scene) {
  for (const auto& o : scene.objects()) {
    objects.push_back(o.name);
    if (!members.count(o.category)) categories.push_back(o.category);
    members[o.category].push_back(o.name);
  }
  for (const auto& l : scene.locations()) locations.push_back(l.name);
  for (const auto& d : scene.drawers()) drawers.push_back(d.name);
  places = locations;
  places.insert(places.end(), drawers.begin(), drawers.end());
  places.push_back("gripper");
}

std::string SceneNames::listed(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

std::string SceneNames::object(const sim::JsonReader& j) const {
  const std::string name = j.string();
  if (!has(objects, name)) j.fail("unknown object '" + name + "' (objects: " + listed(objects) + ")");
  return name;
}

std::string SceneNames::location(const sim::JsonReader& j) const {
  const std::string name = j.string();
  if (!has(locations, name)) j.fail("unknown location '" + name + "' (locations: " + listed(locations) + ")");
  return name;
}

std::string SceneNames::place(const sim::JsonReader& j) const {
  const std::string name = j.string();
  if (!has(places, name)) j.fail("unknown place '" + name + "' (places: " + listed(places) + ")");
  return name;
}

const std::vector<std::string>& SceneNames::category(const sim::JsonReader& j) const {
  const std::string name = j.string();
  const auto it = members.find(name);
  if (it == members.end()) j.fail("unknown category '" + name + "' (categories: " + listed(categories) + ")");
  return it->second;
}

std::string SceneNames::drawer(const sim::JsonReader& j) const {
  if (drawers.size() != 1) j.fail("the scene has " + std::to_string(drawers.size()) + " drawers, not one");
  return drawers.front();
}

bool SceneNames::drawer_open(const sim::JsonReader& j) {
  const std::string state = j.string();
  if (state != "open" && state != "closed") j.fail("expected \"open\" or \"closed\", got '" + state + "'");
  return state == "open";
}

}  // namespace saycan::planner
