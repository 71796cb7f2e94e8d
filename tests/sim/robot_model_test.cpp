#include "sim/robot_model.hpp"

#include <gtest/gtest.h>

using namespace saycan::sim;

TEST(RobotModel, LoadsTheShippedRobot) {
  auto m = RobotModel::from_urdf_file(SAYCAN_MODELS_DIR "/robot/saycan_robot.urdf");
  EXPECT_EQ(m.variable_count(), 8);
}
