#include "cli/world_loading.hpp"

namespace saycan::cli {

sim::Robot load_robot(const Args& args) {
  const auto given = args.value("robot");
  if (given && !given->ends_with(".json")) {
    throw UsageError("--robot takes a robot profile (FILE.json), not '" + *given + "'; the robot id is --robot-id");
  }
  return sim::Robot::load(given.value_or((sim::models_dir() / "robot" / "saycan_robot.json").string()));
}

sim::Scene load_scene(const Args& args) {
  return sim::Scene::load(args.value_or("scene", (sim::models_dir() / "scenes" / "kitchen.json").string()));
}

}  // namespace saycan::cli
