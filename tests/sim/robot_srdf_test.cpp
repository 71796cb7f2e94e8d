// A robot's SRDF: what robot-setup writes loads back as the same matrix and poses, a MoveIt
// configuration's own SRDF loads, a stale or missing one is refused with what to run, and a
// load that reads the matrix takes a fraction of one that samples it, meshes or not.
#include "sim/robot_srdf.hpp"
#include "same_matrix.hpp"
#include "sim/error.hpp"
#include "sim/robot.hpp"
#include "sim/robot_digest.hpp"
#include "sim/srdf.hpp"
#include "sim_test_util.hpp"
#include "support/file_text.hpp"
#include "support/meshed_robot.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <iostream>
#include <string>

using namespace saycan::sim;
using namespace saycan::sim::test;
using saycan::test::file_text;
using saycan::test::ScopedEnv;
using saycan::test::TempDir;

namespace {

const std::filesystem::path kShipped = SAYCAN_MODELS_DIR "/robot";

double seconds_since(std::chrono::steady_clock::time_point began) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
}

std::string refusal(const std::filesystem::path& profile) {
  try {
    Robot::load(profile);
  } catch (const SimError& e) {
    return e.what();
  }
  ADD_FAILURE() << profile << " loaded";
  return "";
}

// A copy of the shipped robot in a folder of its own, its profile edited by `edit`.
// A MoveIt group state of the shipped arm, its joints given from the wrist to the shoulder.
std::string moveit_arm_state(const std::string& name, const std::vector<double>& q) {
  const auto& arm = shipped_arm();
  std::string xml = "<group_state name=\"" + name + "\" group=\"manipulator\">";
  for (int i = arm.dof() - 1; i >= 0; --i)
    xml +=
        "<joint name=\"" + arm.model().joints()[arm.joints()[i]].name + "\" value=\"" + std::to_string(q[i]) + "\"/>";
  return xml + "</group_state>\n";
}

class RobotSrdf : public ::testing::Test {
 protected:
  std::filesystem::path copy_shipped(const std::function<void(nlohmann::json&)>& edit = {}) {
    dir_.write("robot/saycan_robot.urdf", file_text(kShipped / "saycan_robot.urdf"));
    dir_.write("robot/saycan_robot.srdf", file_text(kShipped / "saycan_robot.srdf"));
    auto profile = nlohmann::json::parse(file_text(kShipped / "saycan_robot.json"));
    if (edit) edit(profile);
    return dir_.write("robot/saycan_robot.json", profile.dump(2));
  }

  // What sampling gives, without any cache.
  static const Robot& sampled() {
    static const Robot robot = [] {
      const ScopedEnv no_cache("SAYCAN_CACHE_DIR", "/proc/saycan-no-cache");
      auto profile = RobotProfile::load(kShipped / "saycan_robot.json");
      return Robot::from_profile(profile);
    }();
    return robot;
  }

  TempDir dir_;
  // No cache: every load that does not read an SRDF samples.
  ScopedEnv env_{"SAYCAN_CACHE_DIR", "/proc/saycan-no-cache"};
};

TEST_F(RobotSrdf, TheShippedRobotReadsItsSrdf) {
  const auto setting = srdf_setting(kShipped / "saycan_robot.json");
  ASSERT_TRUE(setting);
  EXPECT_EQ(setting->file, kShipped / "saycan_robot.srdf");
  EXPECT_FALSE(setting->recompute_when_stale);
  const Robot robot = Robot::load(kShipped / "saycan_robot.json");
  // The shipped SRDF was made by robot-setup with the loader's own sampling, so it is the
  // matrix a load without it samples, and the shipped figures stay as they were.
  expect_same_matrix(*robot.self_collision, *sampled().self_collision);
  EXPECT_EQ(Srdf::load(kShipped / "saycan_robot.srdf").digest,
            robot_files_digest(*robot.model, kShipped / "saycan_robot.urdf"));
}

// A shipped SRDF made before a change to the URDF, the profile's poses or the sampling fails
// here, with the command that remakes it.
TEST_F(RobotSrdf, TheShippedSrdfIsWhatRobotSetupMakesNow) {
  EXPECT_EQ(file_text(kShipped / "saycan_robot.srdf"),
            set_up_robot_srdf(kShipped / "saycan_robot.json", kSelfCollisionSamples, {}).to_xml())
      << "run `saycan robot-setup models/robot/saycan_robot.json`";
}

// The second shipped robot, a Panda-like arm of meshes (tools/robot/make_panda_meshes.py): its
// SRDF is what robot-setup makes now, and with it the robot loads within a second, its meshes'
// hulls computed or read from the cache included.
TEST_F(RobotSrdf, TheShippedPandaLoadsWithinASecondFromAnSrdfThatRobotSetupMakesNow) {
  const auto panda = kShipped / "panda" / "panda_mounted.json";
  const auto began = std::chrono::steady_clock::now();
  const Robot robot = Robot::load(panda);
  EXPECT_LT(seconds_since(began), 1.0);
  EXPECT_EQ(file_text(kShipped / "panda" / "panda_mounted.srdf"),
            set_up_robot_srdf(panda, kSelfCollisionSamples, {}).to_xml())
      << "run `saycan robot-setup models/robot/panda/panda_mounted.json`";
  EXPECT_EQ(robot.arm->dof(), 7);
}

TEST_F(RobotSrdf, WhatRobotSetupWritesReadsBackAsTheSameMatrixAndPoses) {
  const auto profile = copy_shipped();
  const Srdf written = set_up_robot_srdf(profile, 300, {});
  const Srdf read = Srdf::parse(written.to_xml());
  const Robot& robot = sampled();
  const auto matrix = SelfCollisionMatrix::compute(*robot.model, 300);
  expect_same_matrix(matrix_from_srdf(read, *robot.model), matrix);
  const auto poses = arm_poses_from_srdf(read, *robot.arm);
  ASSERT_EQ(poses.size(), robot.profile.arm_poses.size());
  for (const auto& [name, q] : robot.profile.arm_poses) {
    ASSERT_TRUE(poses.count(name)) << name;
    EXPECT_EQ(poses.at(name), q) << name;  // exactly: the numbers are written to read back the same
  }
  EXPECT_EQ(read.digest, robot_files_digest(*robot.model, dir_ / "robot" / "saycan_robot.urdf"));
}

TEST_F(RobotSrdf, AMoveItSrdfWrittenByHandLoads) {
  const auto profile = copy_shipped([](nlohmann::json& p) {
    p.erase("poses");  // the SRDF's group states give them
    p["srdf"] = "moveit.srdf";
  });
  dir_.write("robot/moveit.srdf", R"(<?xml version="1.0"?>
<robot name="saycan_robot">
  <group name="manipulator"><chain base_link="arm_base_link" tip_link="tool_frame"/></group>
  <group name="gripper"><joint name="left_finger_joint"/></group>
  )" + moveit_arm_state("tucked", {0, -0.35, 0, 2.5, 0, 1, 0}) +
                                      moveit_arm_state("carry", {0, 0, 0, 1.3, 0, 1.84, 0.5}) + R"(
  <group_state name="open" group="gripper"><joint name="left_finger_joint" value="0"/></group_state>
  <end_effector name="hand" parent_link="tool_frame" group="gripper"/>
  <virtual_joint name="world_joint" type="planar" parent_frame="odom" child_link="base_link"/>
  <disable_collisions link1="base_link" link2="torso_link" reason="Adjacent"/>
  <disable_collisions link1="left_finger_link" link2="right_finger_link" reason="Default"/>
</robot>
)");
  const Robot robot = Robot::load(profile);
  const auto& m = *robot.model;
  EXPECT_FALSE(robot.self_collision->enabled(m.link_index("base_link"), m.link_index("torso_link")));
  EXPECT_FALSE(robot.self_collision->enabled(m.link_index("left_finger_link"), m.link_index("right_finger_link")));
  // Every pair the SRDF does not disable is checked.
  EXPECT_EQ(robot.self_collision->enabled_count(), static_cast<int>(robot.self_collision->pairs().size()) - 2);
  for (const auto& p : robot.self_collision->pairs()) {
    if (m.links()[p.first].name == "left_finger_link" && m.links()[p.second].name == "right_finger_link") {
      EXPECT_EQ(p.reason, SelfCollisionMatrix::Reason::Always);  // MoveIt's Default
    }
  }
  ASSERT_EQ(robot.profile.arm_poses.size(), 2u);
  EXPECT_EQ(robot.arm_pose("tucked"), sampled().arm_pose("tucked"));
  EXPECT_DOUBLE_EQ(robot.arm_pose("carry")[6], 0.5);  // in the chain's order, not the SRDF's
  EXPECT_DOUBLE_EQ(robot.arm_pose("carry")[3], 1.3);
}

TEST_F(RobotSrdf, TheProfilesPosesWinOverTheSrdfs) {
  const auto profile = copy_shipped([](nlohmann::json& p) { p["poses"]["tucked"][0] = 0.25; });
  const Robot robot = Robot::load(profile);
  EXPECT_DOUBLE_EQ(robot.arm_pose("tucked")[0], 0.25);
}

TEST_F(RobotSrdf, AStaleSrdfIsRefusedWithWhatToRun) {
  const auto profile = copy_shipped();
  const auto urdf = dir_ / "robot" / "saycan_robot.urdf";
  dir_.write("robot/saycan_robot.urdf", file_text(urdf) + "<!-- edited -->\n");
  const std::string error = refusal(profile);
  EXPECT_NE(error.find("saycan_robot.srdf is stale"), std::string::npos) << error;
  EXPECT_NE(error.find("run `saycan robot-setup " + profile.string() + "` to remake it"), std::string::npos) << error;
  // As with an edited mesh: its bytes are in the digest as well.
}

TEST_F(RobotSrdf, AStaleOrMissingSrdfIsRecomputedWhereTheProfileAsks) {
  const auto profile = copy_shipped([](nlohmann::json& p) { p["srdf_when_stale"] = "recompute"; });
  dir_.write("robot/saycan_robot.urdf", file_text(dir_ / "robot" / "saycan_robot.urdf") + "<!-- edited -->\n");
  expect_same_matrix(*Robot::load(profile).self_collision, *sampled().self_collision);
  std::filesystem::remove(dir_ / "robot" / "saycan_robot.srdf");
  expect_same_matrix(*Robot::load(profile).self_collision, *sampled().self_collision);
}

TEST_F(RobotSrdf, AMissingSrdfIsRefusedWithWhatToRun) {
  const auto profile = copy_shipped();
  std::filesystem::remove(dir_ / "robot" / "saycan_robot.srdf");
  const std::string error = refusal(profile);
  EXPECT_NE(error.find("srdf: " + (dir_ / "robot" / "saycan_robot.srdf").string() +
                       " does not exist; run `saycan "
                       "robot-setup"),
            std::string::npos)
      << error;
}

TEST_F(RobotSrdf, ABrokenSettingOrSrdfIsRefused) {
  auto profile = copy_shipped([](nlohmann::json& p) { p["srdf_when_stale"] = "ignore"; });
  EXPECT_NE(refusal(profile).find("srdf_when_stale: 'ignore' is neither \"refuse\" nor \"recompute\""),
            std::string::npos);
  profile = copy_shipped();
  dir_.write("robot/saycan_robot.srdf", "<robot name=\"x\"><disable_collisions link1=\"a\"");
  EXPECT_NE(refusal(profile).find("saycan_robot.srdf: not an SRDF: line 1"), std::string::npos) << refusal(profile);
  dir_.write("robot/saycan_robot.srdf", "<robot name=\"x\"><disable_collisions link1=\"a\" link2=\"b\"/></robot>");
  EXPECT_NE(refusal(profile).find("disable_collisions names link 'a', which the URDF does not have"), std::string::npos)
      << refusal(profile);
}

TEST_F(RobotSrdf, LoadingWithTheSrdfTakesAFractionOfSampling) {
  const auto profile = copy_shipped();
  auto began = std::chrono::steady_clock::now();
  Robot::from_profile(RobotProfile::load(profile));  // no profile file: samples
  const double sampling = seconds_since(began);
  double reading = 1e9;
  for (int i = 0; i < 3; ++i) {
    began = std::chrono::steady_clock::now();
    Robot::load(profile);
    reading = std::min(reading, seconds_since(began));
  }
  std::cout << "shipped robot: load " << reading * 1e3 << " ms with the SRDF, " << sampling * 1e3 << " ms sampling\n";
  EXPECT_LT(reading * 5, sampling);
}

// A meshed robot, some thousands of triangles a link: a load with its SRDF within 1 s. The
// SRDF is made from few samples, which changes what it says but not what reading it costs.
TEST_F(RobotSrdf, AMeshedRobotLoadsWithinASecondFromItsSrdf) {
  auto profile = saycan::test::write_meshed_shipped_robot(dir_);
  auto json = nlohmann::json::parse(file_text(profile));
  json["srdf"] = "meshed_robot.srdf";
  dir_.write("robot/meshed_robot.json", json.dump(2));
  dir_.write("robot/meshed_robot.srdf", set_up_robot_srdf(profile, 20, {}).to_xml());
  double reading = 1e9;
  for (int i = 0; i < 2; ++i) {
    const auto began = std::chrono::steady_clock::now();
    const Robot robot = Robot::load(profile);
    reading = std::min(reading, seconds_since(began));
  }
  std::cout << "meshed robot: load " << reading * 1e3 << " ms with the SRDF\n";
  EXPECT_LT(reading, 1.0);

  // The folder moved elsewhere, as to another checkout: the digest holds the mesh paths
  // relative to the URDF, so the SRDF still holds. A mesh edited is another robot.
  std::filesystem::rename(dir_ / "robot", dir_ / "moved");
  profile = dir_ / "moved" / "meshed_robot.json";
  EXPECT_NO_THROW(Robot::load(profile));
  std::string mesh = file_text(dir_ / "moved" / "meshes" / "part_3.stl");
  mesh[0] = 'x';  // in the header, which no reader of STL reads
  dir_.write("moved/meshes/part_3.stl", mesh);
  EXPECT_NE(refusal(profile).find("meshed_robot.srdf is stale"), std::string::npos);
}

// The figures of the README for the meshed robot, in a process of their own (the first load
// reads the meshes, later ones find them parsed): tens of seconds, so run by hand with
// --gtest_also_run_disabled_tests --gtest_filter='*MeshedRobotFigures*'.
TEST_F(RobotSrdf, DISABLED_MeshedRobotFigures) {
  // The SRDF made from one copy serves another, whose meshes this process has not read yet.
  const auto made_from = saycan::test::write_meshed_shipped_robot(dir_, "first");
  const auto sampling_profile = saycan::test::write_meshed_shipped_robot(dir_);
  auto json = nlohmann::json::parse(file_text(sampling_profile));
  json["srdf"] = "meshed_robot.srdf";
  const auto profile = dir_.write("robot/meshed_robot_with_srdf.json", json.dump(2));
  dir_.write("robot/meshed_robot.srdf", set_up_robot_srdf(made_from, 20, {}).to_xml());
  auto began = std::chrono::steady_clock::now();
  Robot::load(profile);
  std::cout << "meshed robot: first load " << seconds_since(began) * 1e3 << " ms with the SRDF\n";
  began = std::chrono::steady_clock::now();
  Robot::load(sampling_profile);
  std::cout << "meshed robot: load " << seconds_since(began) << " s sampling\n";
}

}  // namespace
