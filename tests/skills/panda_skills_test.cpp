// The skills on the second shipped robot, the Panda-like arm: a shorter reach, a palm nearer
// the fingertips and a wrist offset that meets what the shipped arm clears. Each of these
// failed before the skills read the robot: the palm struck every object's top, the wrist
// struck the drawer's wall on the way into it, and the hand, 20 cm wide along its fingers,
// struck the drawer's front wall over a box laid across the drawer.
#include "skills/builtin_skills.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/skill_run.hpp"

#include <gtest/gtest.h>

using namespace saycan;

namespace {

const sim::Robot& panda() {
  static const sim::Robot robot = sim::Robot::load(SAYCAN_MODELS_DIR "/robot/panda/panda_mounted.json");
  return robot;
}

class PandaSkills : public ::testing::Test {
 protected:
  void SetUp() override {
    skills::register_builtin_skills(registry_, test::shipped_scene());
    kitchen_ = std::make_unique<sim::Kitchen>(panda(), test::shipped_scene());
  }
  void run_all(std::initializer_list<const char*> steps) {
    for (const char* step : steps) {
      const auto o = test::run_skill(registry_, *kitchen_, step);
      ASSERT_TRUE(o.ok) << step << ": " << o.reason;
    }
  }

  skills::SkillRegistry registry_;
  std::unique_ptr<sim::Kitchen> kitchen_;
};

TEST_F(PandaSkills, PutsTheAppleInTheDrawer) {
  run_all({"open the drawer", "find an apple", "pick up the apple", "go to the close counter", "put down the apple",
           "close the drawer"});
  EXPECT_EQ(kitchen_->place_of("apple"), "drawer");
}

TEST_F(PandaSkills, PutsTheSpongeInTheDrawer) {
  run_all({"open the drawer", "find a sponge", "pick up the sponge", "go to the close counter", "put down the sponge"});
  EXPECT_EQ(kitchen_->place_of("sponge"), "drawer");
}

TEST_F(PandaSkills, TakesTheEnergyBarOutOfTheDrawer) {
  kitchen_->set_drawer_opening("drawer", test::shipped_scene().drawers().front().travel);
  kitchen_->place("energy bar", "drawer");
  run_all({"go to the close counter", "pick up the energy bar", "go to the user", "put down the energy bar"});
  EXPECT_EQ(kitchen_->place_of("energy bar"), "user");
}

TEST_F(PandaSkills, BringsTheWaterBottleAndASnack) {
  run_all({"find a water bottle", "pick up the water bottle", "go to the user", "put down the water bottle",
           "find an energy bar", "pick up the energy bar", "go to the user", "put down the energy bar"});
  EXPECT_EQ(kitchen_->place_of("water bottle"), "user");
  EXPECT_EQ(kitchen_->place_of("energy bar"), "user");
}

TEST_F(PandaSkills, ThrowsAwayTheSponge) {
  run_all({"find a sponge", "pick up the sponge", "go to the trash can", "put down the sponge"});
  EXPECT_EQ(kitchen_->place_of("sponge"), "trash can");
}

}  // namespace
