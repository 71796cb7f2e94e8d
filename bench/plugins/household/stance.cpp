#include "stance.hpp"

namespace saycan::household {

std::optional<std::string> not_at(sim::Kitchen& kitchen, const std::string& location) {
  const auto here = kitchen.robot_location();
  if (here == location) return std::nullopt;
  return "the robot must be at the " + location + " (it is " + (here ? "at the " + *here : "between locations") + ")";
}

std::string what_is_held(const sim::Kitchen& kitchen) {
  const auto& held = kitchen.sim().held();
  return held ? "it holds the " + *held : "the gripper is empty";
}

std::optional<std::string> not_holding(const sim::Kitchen& kitchen, const std::string& object) {
  if (kitchen.sim().held() == object) return std::nullopt;
  return "the gripper must hold the " + object + " (" + what_is_held(kitchen) + ")";
}

}  // namespace saycan::household
