// A robot's identity: the URDF's robot name and the digest an SRDF records, the same wherever
// the robot's folder is, another for a renamed or edited URDF; and the affordance model a
// profile names, found beside the profile.
#include "sim/robot_identity.hpp"

#include "sim/error.hpp"
#include "sim/srdf.hpp"
#include "support/file_text.hpp"
#include "support/other_robot.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

using namespace saycan::sim;
using saycan::test::file_text;
using saycan::test::ScopedEnv;
using saycan::test::TempDir;

namespace {

const std::filesystem::path kShipped = SAYCAN_MODELS_DIR "/robot";

TEST(RobotIdentity, TheShippedRobotIsItsUrdfsNameAndTheDigestItsSrdfRecords) {
  const auto identity = robot_identity(Robot::load(kShipped / "saycan_robot.json"));
  EXPECT_EQ(identity.name, "saycan_robot");
  EXPECT_EQ(identity.digest, Srdf::load(kShipped / "saycan_robot.srdf").digest);
  EXPECT_EQ(identity.describe(), "saycan_robot (digest " + identity.digest + ")");
}

TEST(RobotIdentity, MovesWithTheRobotsFolderAndChangesWithItsUrdf) {
  TempDir dir;
  const ScopedEnv cache("SAYCAN_CACHE_DIR", (dir / "cache").string());
  const auto shipped = robot_identity(Robot::load(kShipped / "saycan_robot.json"));
  for (const char* file : {"saycan_robot.urdf", "saycan_robot.json", "saycan_robot.srdf"})
    dir.write(std::string("copy/") + file, file_text(kShipped / file));
  EXPECT_EQ(robot_identity(Robot::load(dir / "copy/saycan_robot.json")), shipped);

  const auto other = robot_identity(Robot::load(saycan::test::write_other_robot(dir)));
  EXPECT_EQ(other.name, "other_robot");
  EXPECT_NE(other.digest, shipped.digest);
  // The same name, another URDF: as another robot, which a model trained on the first must not drive.
  dir.write("copy/saycan_robot.urdf", file_text(kShipped / "saycan_robot.urdf") + "<!-- edited -->\n");
  std::filesystem::remove(dir / "copy/saycan_robot.srdf");
  auto profile = nlohmann::json::parse(file_text(dir / "copy/saycan_robot.json"));
  profile.erase("srdf");
  dir.write("copy/saycan_robot.json", profile.dump());
  const auto edited = robot_identity(Robot::load(dir / "copy/saycan_robot.json"));
  EXPECT_EQ(edited.name, shipped.name);
  EXPECT_NE(edited, shipped);
}

TEST(RobotIdentity, JsonRoundTripAndWhatIsNoIdentity) {
  const RobotIdentity identity{"panda", "0123456789abcdef"};
  EXPECT_EQ(robot_identity_json(identity), nlohmann::json::parse(R"({"name": "panda", "digest": "0123456789abcdef"})"));
  EXPECT_EQ(robot_identity_from_json(robot_identity_json(identity)), identity);
  for (const char* bad : {R"("panda")", R"({"name": "panda"})", R"({"name": "panda", "digest": 7})", "null"})
    EXPECT_FALSE(robot_identity_from_json(nlohmann::json::parse(bad))) << bad;
}

TEST(RobotProfileAffordance, IsResolvedAgainstTheProfilesFolderAndOptional) {
  TempDir dir;
  auto profile = nlohmann::json::parse(file_text(kShipped / "saycan_robot.json"));
  EXPECT_EQ(RobotProfile::load(kShipped / "saycan_robot.json").affordance,
            (kShipped / "../affordance.uvfa").lexically_normal());
  profile["affordance"] = "models/mine.uvfa";
  const auto file = dir.write("robot/mine.json", profile.dump());
  const auto loaded = RobotProfile::load(file);
  EXPECT_EQ(loaded.affordance, dir / "robot/models/mine.uvfa");
  EXPECT_EQ(loaded.file, file);
  profile.erase("affordance");
  EXPECT_TRUE(RobotProfile::load(dir.write("robot/none.json", profile.dump())).affordance.empty());
  for (const char* bad : {R"("")", "3"}) {
    profile["affordance"] = nlohmann::json::parse(bad);
    try {
      RobotProfile::load(dir.write("robot/bad.json", profile.dump()));
      ADD_FAILURE() << bad << " was taken";
    } catch (const SimError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.json: affordance: "), std::string::npos) << e.what();
    }
  }
}

}  // namespace
