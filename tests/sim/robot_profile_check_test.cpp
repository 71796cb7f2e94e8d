// Each mistake a robot profile can make is refused when the robot loads, with an error that
// names the profile file, the key, the bad value and what is allowed. The profiles are the
// shipped one with one thing changed, written beside a copy of the shipped URDF.
#include "sim/error.hpp"
#include "sim/robot.hpp"
#include "support/file_text.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <initializer_list>
#include <string>

using namespace saycan::sim;
using saycan::test::file_text;
using saycan::test::ScopedEnv;
using saycan::test::TempDir;

namespace {

const std::filesystem::path kShipped = SAYCAN_MODELS_DIR "/robot";

class RobotProfileCheck : public ::testing::Test {
 protected:
  // Writes the shipped profile, changed by `edit`, and the shipped URDF, changed by
  // `edit_urdf`, into the temporary folder; returns the profile's path.
  std::filesystem::path write_robot(const std::function<void(nlohmann::json&)>& edit,
                                    const std::function<void(std::string&)>& edit_urdf = {}) {
    auto profile = nlohmann::json::parse(file_text(kShipped / "saycan_robot.json"));
    profile.erase("srdf");  // an edited URDF would make the shipped SRDF stale
    edit(profile);
    std::string urdf = file_text(kShipped / "saycan_robot.urdf");
    if (edit_urdf) edit_urdf(urdf);
    dir_.write("saycan_robot.urdf", urdf);
    return dir_.write("saycan_robot.json", profile.dump(2));
  }

  // The load's error, which must hold every one of `parts`.
  void expect_refused(const std::filesystem::path& profile, std::initializer_list<std::string> parts) {
    try {
      Robot::load(profile);
      ADD_FAILURE() << "the profile was accepted";
    } catch (const SimError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(profile.string()), std::string::npos) << message;
      for (const auto& part : parts)
        EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }

  TempDir dir_;
  // The robots that do load keep their matrices out of the user's cache.
  ScopedEnv cache_{"SAYCAN_CACHE_DIR", (dir_ / "cache").string()};
};

TEST_F(RobotProfileCheck, TheShippedProfileLoads) {
  const auto profile = write_robot([](nlohmann::json&) {});
  EXPECT_NO_THROW(Robot::load(profile));
}

TEST_F(RobotProfileCheck, AFingerJointOnTheArmIsRefused) {
  const auto profile = write_robot([](nlohmann::json& p) { p["gripper"]["finger_joint"] = "elbow_joint"; });
  expect_refused(profile, {"gripper.finger_joint", "'elbow_joint' is a joint of the arm",
                           "below gripper.link 'gripper_link'", "left_finger_joint"});
}

TEST_F(RobotProfileCheck, AFixedOrUnknownFingerJointIsRefused) {
  expect_refused(write_robot([](nlohmann::json& p) { p["gripper"]["finger_joint"] = "tool_joint"; }),
                 {"gripper.finger_joint", "'tool_joint' is a fixed joint", "left_finger_joint"});
  expect_refused(write_robot([](nlohmann::json& p) { p["gripper"]["finger_joint"] = "thumb_joint"; }),
                 {"gripper.finger_joint", "'thumb_joint' is not a joint of saycan_robot.urdf"});
}

TEST_F(RobotProfileCheck, AFingerJointThatFollowsAnotherIsRefused) {
  const auto profile = write_robot([](nlohmann::json& p) { p["gripper"]["finger_joint"] = "right_finger_joint"; });
  expect_refused(profile, {"gripper.finger_joint", "'right_finger_joint' follows 'left_finger_joint'"});
}

TEST_F(RobotProfileCheck, AFingerJointAboveTheGripperIsRefused) {
  // The gripper named by the tool frame, fixed below the palm: the finger joints hang beside it.
  const auto profile = write_robot([](nlohmann::json& p) { p["gripper"]["link"] = "tool_frame"; });
  expect_refused(profile, {"gripper.finger_joint", "'left_finger_joint' does not hang below gripper.link 'tool_frame'",
                           "(in saycan_robot.urdf: none)"});
}

TEST_F(RobotProfileCheck, ClosedAndOpenOutsideTheJointLimitsAreRefused) {
  expect_refused(write_robot([](nlohmann::json& p) { p["gripper"]["closed"] = 0.2; }),
                 {"gripper.closed", "0.2 is outside the limits of left_finger_joint in saycan_robot.urdf, [0, 0.045]"});
  expect_refused(write_robot([](nlohmann::json& p) { p["gripper"]["open"] = -0.01; }),
                 {"gripper.open", "-0.01 is outside the limits of left_finger_joint"});
}

TEST_F(RobotProfileCheck, ClosedAtTheOpenValueIsRefused) {
  const auto profile = write_robot([](nlohmann::json& p) { p["gripper"]["closed"] = 0.0; });
  expect_refused(profile, {"gripper.closed",
                           "0 is gripper.open's value; expected another value in the limits of "
                           "left_finger_joint in saycan_robot.urdf, [0, 0.045]"});
}

TEST_F(RobotProfileCheck, AMaxOpeningWiderThanTheOpenFingersIsRefused) {
  // The shipped fingers are 0.1 m apart when open.
  expect_refused(write_robot([](nlohmann::json& p) { p["gripper"]["max_opening"] = 0.12; }),
                 {"gripper.max_opening", "0.12 m is wider than the fingers open; expected at most 0.1 m",
                  "between left_finger_link and right_finger_link at gripper.open (0)"});
  // Narrower than the fingers open is a choice the profile may make.
  EXPECT_NO_THROW(Robot::load(write_robot([](nlohmann::json& p) { p["gripper"]["max_opening"] = 0.06; })));
}

TEST_F(RobotProfileCheck, AGripperLinkTheArmDoesNotCarryIsRefused) {
  // The base, the wrist link with the wrist's roll between it and the tip, and a finger.
  for (const std::string link : {"base_link", "wrist_link", "left_finger_link"}) {
    SCOPED_TRACE(link);
    expect_refused(write_robot([&](nlohmann::json& p) { p["gripper"]["link"] = link; }),
                   {"gripper.link", "'" + link + "' does not move with arm.tip_link 'tool_frame'",
                    "expected the tip link or a link joined to it by fixed joints only"});
  }
}

TEST_F(RobotProfileCheck, NumbersThatMustBePositiveAreRefusedAtZeroOrBelow) {
  for (const auto& [section, key] : {std::pair{"base", "max_linear_velocity"},
                                     std::pair{"base", "max_angular_velocity"}, std::pair{"gripper", "max_opening"}}) {
    for (const double value : {0.0, -1.0}) {
      SCOPED_TRACE(std::string(key) + " " + std::to_string(value));
      expect_refused(write_robot([&](nlohmann::json& p) { p[section][key] = value; }),
                     {std::string(section) + "." + key, "expected a positive number, got " + std::to_string(value)});
    }
  }
}

TEST_F(RobotProfileCheck, AMissingTuckedOrCarryPoseIsRefused) {
  expect_refused(
      write_robot([](nlohmann::json& p) { p["poses"].erase("tucked"); }),
      {"poses.tucked", "missing; expected 7 joint values of the arm (shoulder_pan_joint, shoulder_lift_joint"});
  expect_refused(write_robot([](nlohmann::json& p) { p.erase("poses"); }), {"poses.tucked", "missing"});
  expect_refused(write_robot([](nlohmann::json& p) { p["poses"].erase("carry"); }), {"poses.carry", "missing"});
}

TEST_F(RobotProfileCheck, APoseOfTheWrongLengthIsRefused) {
  const auto profile = write_robot([](nlohmann::json& p) { p["poses"]["tucked"].erase(6); });
  expect_refused(profile, {"poses.tucked", "6 values; expected 7, one for each joint of the arm", "wrist_roll_joint"});
}

TEST_F(RobotProfileCheck, APoseOutsideTheJointLimitsIsRefused) {
  const auto profile = write_robot([](nlohmann::json& p) { p["poses"]["tucked"][3] = 3.0; });
  expect_refused(profile,
                 {"poses.tucked[3]", "3 is outside the limits of elbow_joint in saycan_robot.urdf, [-2.5, 2.5]"});
}

TEST_F(RobotProfileCheck, AContinuousJointTakesAnyAngleInAPose) {
  const auto profile = write_robot([](nlohmann::json& p) { p["poses"]["tucked"][6] = 4.0; });  // wrist_roll_joint
  EXPECT_NO_THROW(Robot::load(profile));
}

TEST_F(RobotProfileCheck, AnArmJointVelocityThatIsNotAPositiveNumberIsRefused) {
  // Each had become 1.0 rad/s without a word.
  for (const std::string velocity : {"0", "-1", "nan", "inf"}) {
    const auto profile =
        write_robot([](nlohmann::json&) {},
                    [&](std::string& urdf) {
                      const std::string elbow = "lower=\"-2.5\" upper=\"2.5\" effort=\"30\" velocity=\"1.7\"";
                      urdf.replace(urdf.find(elbow), elbow.size(),
                                   "lower=\"-2.5\" upper=\"2.5\" effort=\"30\" velocity=\"" + velocity + "\"");
                    });
    SCOPED_TRACE(velocity);
    if (velocity == "0" || velocity == "-1") {
      expect_refused(profile, {"arm: joint elbow_joint of saycan_robot.urdf has velocity limit " + velocity,
                               "expected a finite <limit velocity> above 0 rad/s"});
    } else {
      // urdfdom may refuse these as no number at all, before the profile check sees them.
      EXPECT_THROW(Robot::load(profile), SimError);
    }
  }
}

}  // namespace
