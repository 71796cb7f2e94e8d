// The skills plugged in for the benchmark, loaded from the build's ready directory into a
// registry beside the built-in ones, as `--plugins` loads them: the six skills with their
// families, and each new skill run through planned motions where it should succeed and where
// it must fail, with the reason it gives a person.
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/skill_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

const std::filesystem::path kBenchPluginDir = SAYCAN_BENCH_PLUGIN_DIR;

class HouseholdSkills : public ::testing::Test {
 protected:
  void SetUp() override {
    skills::register_builtin_skills(registry_, shipped_scene());
    report_ = skills::load_plugin_directory(kBenchPluginDir, registry_, shipped_scene());
    kitchen_ = std::make_unique<sim::Kitchen>(shipped_robot(), shipped_scene());
  }

  skills::SkillOutcome run(const std::string& text) { return test::run_skill(registry_, *kitchen_, text); }

  // The arm ends tucked, or in its carry pose with something in hand, as after any skill.
  void expect_arm_at_rest() {
    const auto& arm = *shipped_robot().arm;
    const auto& rest = shipped_robot().arm_pose(kitchen_->sim().held() ? "carry" : "tucked");
    EXPECT_LT((arm.extract(kitchen_->sim().state().q) - rest).cwiseAbs().maxCoeff(), 1e-6);
  }

  // Runs `text`, which must succeed, move the robot for a while and leave the symbolic state
  // as its ideal effect says (run_skill checks that).
  void expect_succeeds(const std::string& text) {
    const double clock = kitchen_->sim().clock();
    const auto o = run(text);
    ASSERT_TRUE(o.ok) << text << ": " << o.reason;
    EXPECT_GT(o.duration, 0.1) << text;
    EXPECT_DOUBLE_EQ(o.duration, kitchen_->sim().clock() - clock);
    expect_arm_at_rest();
  }

  skills::SkillRegistry registry_;
  skills::PluginLoadReport report_;
  std::unique_ptr<sim::Kitchen> kitchen_;
};

TEST_F(HouseholdSkills, TheDirectoryHoldsTheSixSkillsWithTheirFamilies) {
  ASSERT_TRUE(report_.skipped.empty()) << report_.skipped.front().error;
  ASSERT_EQ(report_.loaded.size(), 2u);
  EXPECT_EQ(report_.loaded[0].file.filename(), "household.so");
  EXPECT_EQ(report_.loaded[0].skills, 5u);
  EXPECT_EQ(report_.loaded[1].file.filename(), "wipe_table.so");
  EXPECT_EQ(report_.loaded[1].skills, 1u);
  const std::map<std::string, std::string> families = {
      {"empty the trash can", "empty"}, {"wave to the user", "wave"}, {"shake the water bottle", "shake"},
      {"weigh the orange", "weigh"},    {"sweep the floor", "sweep"}, {"wipe the table", "wipe"}};
  for (const auto& [text, family] : families) {
    const auto* e = registry_.entry(text);
    ASSERT_NE(e, nullptr) << text;
    EXPECT_EQ(e->skill->family(), family) << text;
    EXPECT_EQ(std::filesystem::path(e->origin).parent_path(), kBenchPluginDir) << text;
  }
  EXPECT_EQ(registry_.at("shake the water bottle").goal().object->name, "water bottle");
  EXPECT_EQ(registry_.at("weigh the orange").goal().object->category, "fruit");
  EXPECT_EQ(registry_.at("wave to the user").goal().location->kind, "person");
  EXPECT_EQ(registry_.at("empty the trash can").goal().location->kind, "bin");
  EXPECT_FALSE(registry_.at("sweep the floor").goal().object);
  EXPECT_FALSE(registry_.at("sweep the floor").goal().location);
}

TEST_F(HouseholdSkills, WavesAtTheUser) {
  kitchen_->stand_at("user");
  expect_succeeds("wave to the user");
  // With something in hand, it waves all the same and carries it on.
  ASSERT_TRUE(kitchen_->hold("sponge"));
  expect_succeeds("wave to the user");
}

TEST_F(HouseholdSkills, WavingNeedsTheRobotAtTheUser) {
  const auto before = kitchen_->symbolic();
  const auto o = run("wave to the user");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the robot must be at the user (it is at the close counter)");
  EXPECT_EQ(kitchen_->symbolic(), before);
}

TEST_F(HouseholdSkills, ShakesTheWaterBottleInHand) {
  kitchen_->stand_at("far counter");
  ASSERT_TRUE(kitchen_->hold("water bottle"));
  expect_succeeds("shake the water bottle");
  EXPECT_EQ(kitchen_->symbolic().holding, "water bottle");
}

TEST_F(HouseholdSkills, ShakingNeedsTheBottleInTheGripper) {
  EXPECT_EQ(run("shake the water bottle").reason, "the gripper must hold the water bottle (the gripper is empty)");
  ASSERT_TRUE(kitchen_->hold("coke can"));
  EXPECT_EQ(run("shake the water bottle").reason, "the gripper must hold the water bottle (it holds the coke can)");
}

TEST_F(HouseholdSkills, WeighsTheOrangeByLiftingIt) {
  kitchen_->stand_at("table");
  ASSERT_TRUE(kitchen_->hold("orange"));
  expect_succeeds("weigh the orange");
  EXPECT_EQ(kitchen_->symbolic().holding, "orange");
}

TEST_F(HouseholdSkills, WeighingNeedsTheOrangeInTheGripper) {
  ASSERT_TRUE(kitchen_->hold("apple"));
  const auto o = run("weigh the orange");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the gripper must hold the orange (it holds the apple)");
  EXPECT_TRUE(o.refused);
}

TEST_F(HouseholdSkills, SweepsTheFloorWhereverItStands) {
  for (const char* location : {"close counter", "table", "user", "trash can", "far counter"}) {
    kitchen_->stand_at(location);
    SCOPED_TRACE(location);
    expect_succeeds("sweep the floor");
  }
}

TEST_F(HouseholdSkills, SweepingNeedsAnEmptyGripper) {
  ASSERT_TRUE(kitchen_->hold("sponge"));
  const auto o = run("sweep the floor");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the gripper must be empty to sweep the floor (it holds the sponge)");
}

TEST_F(HouseholdSkills, EmptiesTheTrashCanAndSetsItBackWhereItStood) {
  kitchen_->place("coke can", "trash can");
  kitchen_->place("apple", "trash can");
  kitchen_->stand_at("trash can");
  const Eigen::Isometry3d can = kitchen_->world().obstacle_pose("trash can");
  expect_succeeds("empty the trash can");
  const auto after = kitchen_->symbolic();
  EXPECT_EQ(after.objects.at("coke can"), "taken out");
  EXPECT_EQ(after.objects.at("apple"), "taken out");
  EXPECT_EQ(after.objects.at("pepsi can"), "close counter");
  EXPECT_FALSE(after.holding);
  EXPECT_LT((kitchen_->world().obstacle_pose("trash can").matrix() - can.matrix()).cwiseAbs().maxCoeff(), 1e-3);
  // Emptied, there is nothing left to empty.
  EXPECT_EQ(run("empty the trash can").reason, "the trash can is already empty");
}

TEST_F(HouseholdSkills, EmptyingNeedsTheRobotThereWithAnEmptyGripperAndSomethingInTheCan) {
  kitchen_->stand_at("trash can");
  EXPECT_EQ(run("empty the trash can").reason, "the trash can is already empty");
  kitchen_->place("coke can", "trash can");
  kitchen_->stand_at("table");
  EXPECT_EQ(run("empty the trash can").reason, "the robot must be at the trash can (it is at the table)");
  kitchen_->stand_at("trash can");
  ASSERT_TRUE(kitchen_->hold("orange"));
  EXPECT_EQ(run("empty the trash can").reason,
            "the gripper must be empty to take hold of the trash can (it holds the orange)");
  EXPECT_EQ(kitchen_->symbolic().objects.at("coke can"), "trash can");
}

}  // namespace
