// Loads the robot and the scene a command works on, from --robot and --scene or the shipped
// defaults under models/ (or $SAYCAN_MODELS_DIR).
#pragma once

#include "cli/cli.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"

namespace saycan::cli {

inline const Option kRobotOption = {"robot", "FILE",
                                    "robot profile (JSON beside its URDF; default models/robot/saycan_robot.json)"};
inline const Option kSceneOption = {"scene", "FILE", "scene (default models/scenes/kitchen.json)"};
// What every command that loads the robot and its scene takes.
inline const Options kWorldOptions = {kRobotOption, kSceneOption};

// A --robot that is no .json file is taken for the robot id it meant before --robot-id and
// refused with a usage error that says so.
sim::Robot load_robot(const Args& args);
sim::Scene load_scene(const Args& args);

}  // namespace saycan::cli
