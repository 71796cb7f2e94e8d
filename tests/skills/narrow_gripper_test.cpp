// A gripper that opens less than an object is wide refuses it before moving, saying how wide
// each is, and still takes what fits between its fingers.
#include "sim/kitchen.hpp"
#include "skills/builtin_skills.hpp"
#include "support/file_text.hpp"
#include "support/scoped_env.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/skill_run.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace saycan;

namespace {

const std::filesystem::path kShipped = SAYCAN_MODELS_DIR "/robot";

class NarrowGripper : public ::testing::Test {
 protected:
  // The shipped robot with a profile that lets its fingers open to 6 cm only.
  NarrowGripper() {
    auto profile = nlohmann::json::parse(test::file_text(kShipped / "saycan_robot.json"));
    profile.erase("srdf");  // sampled instead, in the test's own cache
    profile["gripper"]["max_opening"] = 0.06;
    dir_.write("saycan_robot.urdf", test::file_text(kShipped / "saycan_robot.urdf"));
    robot_ = sim::Robot::load(dir_.write("saycan_robot.json", profile.dump(2)));
    skills::register_builtin_skills(registry_, test::shipped_scene());
  }

  test::TempDir dir_;
  test::ScopedEnv cache_{"SAYCAN_CACHE_DIR", (dir_ / "cache").string()};
  sim::Robot robot_;
  skills::SkillRegistry registry_;
};

TEST_F(NarrowGripper, AnObjectWiderThanTheGripperOpensIsRefusedBeforeAnythingMoves) {
  sim::Kitchen kitchen(robot_, test::shipped_scene());
  ASSERT_TRUE(test::run_skill(registry_, kitchen, "find a water bottle").ok);
  const sim::RobotState before = kitchen.sim().state();
  const auto outcome = test::run_skill(registry_, kitchen, "pick up the water bottle");
  EXPECT_FALSE(outcome.ok);
  EXPECT_EQ(outcome.reason, "cannot grasp the water bottle: 0.070 m wide, the gripper opens to 0.060 m");
  EXPECT_EQ(kitchen.sim().state().q, before.q);
  EXPECT_FALSE(kitchen.sim().held());
}

TEST_F(NarrowGripper, AnObjectThatFitsIsPickedUp) {
  sim::Kitchen kitchen(robot_, test::shipped_scene());
  for (const char* step : {"find an energy bar", "pick up the energy bar"}) {
    const auto outcome = test::run_skill(registry_, kitchen, step);
    ASSERT_TRUE(outcome.ok) << step << ": " << outcome.reason;
  }
  EXPECT_EQ(kitchen.sim().held(), "energy bar");
}

}  // namespace
