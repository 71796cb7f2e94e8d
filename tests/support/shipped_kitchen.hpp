// The shipped robot and kitchen, loaded once per test binary: loading the robot builds its
// self-collision matrix, which is too slow to repeat per test or per suite.
#pragma once

#include "sim/robot.hpp"
#include "sim/scene.hpp"

namespace saycan::test {

inline const sim::Robot& shipped_robot() {
  static const sim::Robot robot = sim::Robot::load(SAYCAN_MODELS_DIR "/robot/saycan_robot.json");
  return robot;
}

inline const sim::Scene& shipped_scene() {
  static const sim::Scene scene = sim::Scene::load(SAYCAN_MODELS_DIR "/scenes/kitchen.json");
  return scene;
}

}  // namespace saycan::test
