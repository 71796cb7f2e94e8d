// Every family succeeds from a suitable state, with the symbolic effect its text promises,
// and fails from an unsuitable one with the physical reason.
#include "skills/builtin_skills.hpp"

#include <gtest/gtest.h>

using namespace saycan;

namespace {

class SkillFamilies : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new sim::Robot(sim::Robot::load(SAYCAN_MODELS_DIR "/robot/saycan_robot.json"));
    scene_ = new sim::Scene(sim::Scene::load(SAYCAN_MODELS_DIR "/scenes/kitchen.json"));
    registry_ = new skills::SkillRegistry();
    skills::register_builtin_skills(*registry_, *scene_);
  }
  static void TearDownTestSuite() {
    delete registry_;
    delete scene_;
    delete robot_;
  }
  void SetUp() override { kitchen_ = std::make_unique<sim::Kitchen>(*robot_, *scene_); }

  // Runs a skill and checks that, when it succeeds, the state is what its ideal effect says.
  skills::SkillOutcome run(const std::string& text) {
    const auto& skill = registry_->at(text);
    auto expected = kitchen_->symbolic();
    const bool possible = skill.apply_ideal(expected);
    const auto outcome = skill.execute(*kitchen_);
    if (outcome.ok) {
      EXPECT_TRUE(possible) << text << " succeeded where its ideal effect says it cannot";
      EXPECT_EQ(kitchen_->symbolic().to_json(), expected.to_json()) << text;
    }
    return outcome;
  }

  static sim::Robot* robot_;
  static sim::Scene* scene_;
  static skills::SkillRegistry* registry_;
  std::unique_ptr<sim::Kitchen> kitchen_;
};

sim::Robot* SkillFamilies::robot_ = nullptr;
sim::Scene* SkillFamilies::scene_ = nullptr;
skills::SkillRegistry* SkillFamilies::registry_ = nullptr;

TEST_F(SkillFamilies, TheKitchenHasFiftyThreeSkills) {
  EXPECT_EQ(registry_->size(), 53u);
  for (const char* text : {"find a coke can", "find an apple", "find an energy bar", "go to the close counter", "go to the user",
                           "pick up the 7up can", "put down the sponge", "open the drawer", "close the drawer", "done"}) {
    EXPECT_NE(registry_->find(text), nullptr) << text;
  }
}

TEST_F(SkillFamilies, FetchesADrinkForTheUser) {
  for (const char* step : {"find a 7up can", "pick up the 7up can", "go to the user", "put down the 7up can"}) {
    const auto o = run(step);
    ASSERT_TRUE(o.ok) << step << ": " << o.reason;
    EXPECT_GT(o.duration, 0.0) << step;
  }
  EXPECT_EQ(kitchen_->place_of("7up can"), "user");
}

TEST_F(SkillFamilies, ThrowsAwayIntoTheTrashCan) {
  for (const char* step : {"find an apple", "pick up the apple", "go to the trash can", "put down the apple"}) {
    const auto o = run(step);
    ASSERT_TRUE(o.ok) << step << ": " << o.reason;
  }
  EXPECT_EQ(kitchen_->place_of("apple"), "trash can");
}

TEST_F(SkillFamilies, MovesAnObjectToTheTable) {
  for (const char* step : {"find a coke can", "pick up the coke can", "go to the table", "put down the coke can"}) {
    const auto o = run(step);
    ASSERT_TRUE(o.ok) << step << ": " << o.reason;
  }
  EXPECT_EQ(kitchen_->place_of("coke can"), "table");
}

TEST_F(SkillFamilies, OpensTheDrawerPutsSomethingInAndClosesIt) {
  for (const char* step : {"open the drawer", "find a sponge", "pick up the sponge", "go to the close counter", "put down the sponge", "close the drawer"}) {
    const auto o = run(step);
    ASSERT_TRUE(o.ok) << step << ": " << o.reason;
  }
  EXPECT_EQ(kitchen_->place_of("sponge"), "drawer");
  EXPECT_FALSE(kitchen_->drawer_open("drawer"));
}

TEST_F(SkillFamilies, PickFailsWithTheHandFull) {
  ASSERT_TRUE(run("find a coke can").ok);
  ASSERT_TRUE(run("pick up the coke can").ok);
  const auto o = run("pick up the pepsi can");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the gripper already holds the coke can");
}

TEST_F(SkillFamilies, PickFailsForAnObjectElsewhere) {
  const auto o = run("pick up the orange");
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.reason.find("not within reach (it is at the table"), std::string::npos) << o.reason;
}

TEST_F(SkillFamilies, PutDownFailsWithoutTheObject) {
  const auto o = run("put down the apple");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the gripper holds nothing");
}

TEST_F(SkillFamilies, DrawerFailsWhenAlreadyInThatState) {
  const auto o = run("close the drawer");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the drawer is already closed");
}

TEST_F(SkillFamilies, DrawerFailsFromAcrossTheKitchen) {
  ASSERT_TRUE(run("go to the table").ok);
  const auto o = run("open the drawer");
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.reason.find("out of reach from here"), std::string::npos) << o.reason;
}

TEST_F(SkillFamilies, DoneDoesNothing) {
  const auto before = kitchen_->symbolic();
  const auto o = run("done");
  EXPECT_TRUE(o.ok);
  EXPECT_EQ(o.duration, 0.0);
  EXPECT_EQ(kitchen_->symbolic(), before);
}

}  // namespace

namespace {

TEST_F(SkillFamilies, WithNoiseAGraspSometimesSlips) {
  int slipped = 0, held = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    sim::Kitchen k(*robot_, *scene_, seed);
    k.noise.enabled = true;
    k.noise.slip_base = 0.3;  // exaggerated, so that a few tries show both outcomes
    ASSERT_TRUE(registry_->at("find a water bottle").execute(k).ok);
    const auto o = registry_->at("pick up the water bottle").execute(k);
    if (o.ok) ++held;
    if (o.reason == "the water bottle slipped from the gripper") {
      ++slipped;
      EXPECT_FALSE(k.sim().held());
      EXPECT_EQ(k.place_of("water bottle"), "far counter");
    }
  }
  EXPECT_GT(slipped, 0);
  EXPECT_GT(held, 0);
}

}  // namespace
