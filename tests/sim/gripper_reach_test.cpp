// What a gripper's geometry allows a grasp: read from the shipped robot, and from hands built
// to show each part's role.
#include "sim/gripper_reach.hpp"
#include "sim_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace saycan::sim;

namespace {

// A hand whose tool frame stands 0.12 m out from its base, with the palm's collision elements
// and those of one finger, on a prismatic joint 0.05 m out.
RobotModel hand(const std::string& palm, const std::string& finger) {
  return RobotModel::from_urdf_string(R"(<robot name="hand">
    <link name="hand">)" + palm + R"(</link>
    <joint name="finger_joint" type="prismatic"><parent link="hand"/><child link="finger"/>
      <origin xyz="0 0.03 0.05"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
    <link name="finger">)" + finger + R"(</link>
    <joint name="tool_joint" type="fixed"><parent link="hand"/><child link="tool"/><origin xyz="0 0 0.12"/></joint>
    <link name="tool"/>
  </robot>)",
                                      "");
}

std::string box_at(double z, double length) {
  return "<collision><origin xyz=\"0 0 " + std::to_string(z) + "\"/><geometry><box size=\"0.02 0.02 " +
         std::to_string(length) + "\"/></geometry></collision>";
}

TEST(GripperReach, TheShippedGripper) {
  // Palm box from 0 to 0.05, tool at 0.12; fingers from 0.05 to 0.13.
  const auto r = gripper_reach(*saycan::sim::test::shipped_robot(), "gripper_link", "tool_frame");
  EXPECT_NEAR(r.palm_clearance, 0.07, 1e-9);
  EXPECT_NEAR(r.fingertip_extent, 0.01, 1e-9);
  EXPECT_NEAR(r.half_width, 0.07, 1e-9);  // the palm, 14 cm along the fingers' axis
  EXPECT_NEAR(r.half_depth, 0.025, 1e-9);
}

TEST(GripperReach, APalmNearerTheToolLeavesLessDepth) {
  const auto r = gripper_reach(hand(box_at(0.05, 0.1), box_at(0.03, 0.06)), "hand", "tool");
  EXPECT_NEAR(r.palm_clearance, 0.02, 1e-9);     // the palm reaches 0.10 of the tool's 0.12
  EXPECT_NEAR(r.fingertip_extent, -0.01, 1e-9);  // the fingertips end 1 cm short of the tool
}

TEST(GripperReach, PartsWithoutGeometryTouchNothing) {
  const auto r = gripper_reach(hand("", ""), "hand", "tool");
  EXPECT_TRUE(std::isinf(r.palm_clearance));
  EXPECT_EQ(r.fingertip_extent, 0.0);
}

}  // namespace
