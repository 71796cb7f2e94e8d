// Loads the robot and the scene a command works on, from --robot and --scene or the shipped
// defaults under models/ (or $SAYCAN_MODELS_DIR).
#pragma once

#include "cli/cli.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"

namespace saycan::cli {

// `option` names the robot profile's option: "robot", or "robot-profile" where --robot is an id.
sim::Robot load_robot(const Args& args, const std::string& option = "robot");
sim::Scene load_scene(const Args& args);

}  // namespace saycan::cli
