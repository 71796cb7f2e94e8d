// Every family succeeds from a suitable state, with the symbolic effect its text promises,
// and fails from an unsuitable one with the physical reason.
#include "skills/builtin_skills.hpp"
#include "skills/execution.hpp"
#include "skills/pick_skill.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/skill_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

class SkillFamilies : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new skills::SkillRegistry();
    skills::register_builtin_skills(*registry_, shipped_scene());
  }
  static void TearDownTestSuite() { delete registry_; }
  void SetUp() override { kitchen_ = std::make_unique<sim::Kitchen>(shipped_robot(), shipped_scene()); }

  skills::SkillOutcome run(const std::string& text) { return test::run_skill(*registry_, *kitchen_, text); }

  static skills::SkillRegistry* registry_;
  std::unique_ptr<sim::Kitchen> kitchen_;
};

skills::SkillRegistry* SkillFamilies::registry_ = nullptr;

TEST_F(SkillFamilies, TheKitchenHasFiftyThreeSkills) {
  EXPECT_EQ(registry_->size(), 53u);
  for (const char* text :
       {"find a coke can", "find an apple", "find an energy bar", "go to the close counter", "go to the user",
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
  for (const char* step : {"open the drawer", "find a sponge", "pick up the sponge", "go to the close counter",
                           "put down the sponge", "close the drawer"}) {
    const auto o = run(step);
    ASSERT_TRUE(o.ok) << step << ": " << o.reason;
  }
  EXPECT_EQ(kitchen_->place_of("sponge"), "drawer");
  EXPECT_FALSE(kitchen_->drawer_open("drawer"));
}

TEST_F(SkillFamilies, ThreeThingsGoIntoTheDrawerOneAfterAnother) {
  // The bared strip of the drawer's floor holds three fruit or three cans only where each is
  // laid against a wall or the one before it; laid anywhere, the third found no room.
  for (const auto& objects : {std::vector<std::string>{"apple", "orange", "lime"},
                              std::vector<std::string>{"7up can", "coke can", "pepsi can"}}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(objects.front() + ", seed " + std::to_string(seed));
      kitchen_ = std::make_unique<sim::Kitchen>(shipped_robot(), shipped_scene(), seed);
      kitchen_->set_drawer_opening("drawer", shipped_scene().drawers().front().travel);
      for (const auto& object : objects) {
        ASSERT_TRUE(kitchen_->hold(object));
        kitchen_->stand_at("close counter");
        const auto o = run("put down the " + object);
        ASSERT_TRUE(o.ok) << object << ": " << o.reason;
        EXPECT_EQ(kitchen_->place_of(object), "drawer");
      }
    }
  }
}

TEST_F(SkillFamilies, PutDownSlidesAlongACrowdedCounterToAFreeSpot) {
  // At the start, before the close counter's front row: the spot the sponge leaves is out of
  // reach from there.
  ASSERT_TRUE(kitchen_->hold("sponge"));
  const double x_before = kitchen_->sim().state().base.x;
  const auto o = run("put down the sponge");
  ASSERT_TRUE(o.ok) << o.reason;
  EXPECT_EQ(kitchen_->place_of("sponge"), "close counter");
  EXPECT_GT(std::abs(kitchen_->sim().state().base.x - x_before), 0.05);
}

// The far counter's front row is full from where the robot stands: the free spots are at its
// ends and at its back. A slide toward a spot at the back, out of the arm's reach from the
// whole edge, would fail again; the slide goes only where the spot is within reach.
TEST_F(SkillFamilies, PutDownOnTheFullFarCounterSlidesOnlyToASpotWithinReach) {
  int slid = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    sim::Kitchen k(shipped_robot(), shipped_scene(), seed);
    k.noise.enabled = true;
    k.noise.slip_base = 0.0;
    k.stand_at("far counter");
    ASSERT_TRUE(k.hold("energy bar"));
    const double x_before = k.sim().state().base.x;
    const auto o = registry_->at("put down the energy bar").execute(k);
    ASSERT_TRUE(o.ok) << "seed " << seed << ": " << o.reason;
    EXPECT_EQ(k.place_of("energy bar"), "far counter") << "seed " << seed;
    if (std::abs(k.sim().state().base.x - x_before) > 0.05) ++slid;
  }
  EXPECT_GT(slid, 0);
}

TEST_F(SkillFamilies, WhatIsPlacedInTheDrawerCanBeTakenOutWhenItIsOpen) {
  for (const char* object : {"rice chips", "energy bar", "apple", "jalapeno chips", "kettle chips", "water bottle"}) {
    SCOPED_TRACE(object);
    SetUp();
    kitchen_->set_drawer_opening("drawer", shipped_scene().drawers().front().travel);
    kitchen_->place(object, "drawer");
    kitchen_->stand_at("table");
    for (const std::string& step : {"find " + skills::with_article(object), "pick up the " + std::string(object)}) {
      const auto r = run(step);
      ASSERT_TRUE(r.ok) << step << ": " << r.reason;
    }
  }
}

TEST_F(SkillFamilies, ATallThingGoesIntoTheDrawerAndComesBackOut) {
  // The bags and the bottle stand nearly as tall as the space under the counter top: the hand
  // must stay in front of it, going in as coming out, from any kitchen.
  for (const char* object : {"jalapeno chips", "kettle chips", "water bottle"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(std::string(object) + ", seed " + std::to_string(seed));
      kitchen_ = std::make_unique<sim::Kitchen>(shipped_robot(), shipped_scene(), seed);
      const std::string found = "find " + skills::with_article(object), pick = "pick up the " + std::string(object);
      for (const std::string& step :
           {std::string("open the drawer"), found, pick, std::string("go to the close counter"),
            "put down the " + std::string(object), std::string("go to the table"), found, pick}) {
        const auto r = run(step);
        ASSERT_TRUE(r.ok) << step << ": " << r.reason;
        if (step.starts_with("put down")) {
          EXPECT_EQ(kitchen_->place_of(object), "drawer");
        }
      }
    }
  }
}

TEST_F(SkillFamilies, ARoundObjectAmongOthersOnTheFarCounterIsPickedUp) {
  // Wherever the lime is set down among the cans and bags, one of the ways a hand can close
  // on a sphere goes straight down clear of them.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    kitchen_ = std::make_unique<sim::Kitchen>(shipped_robot(), shipped_scene(), seed);
    kitchen_->place("lime", "far counter");
    for (const std::string step : {"find a lime", "pick up the lime"}) {
      const auto r = run(step);
      ASSERT_TRUE(r.ok) << step << ": " << r.reason;
    }
  }
}

TEST_F(SkillFamilies, APickTheArmCannotMakeFromWhereTheRobotStandsMovesToFaceTheObject) {
  // From the far counter's middle, the bag at its end is beyond what the arm reaches.
  ASSERT_TRUE(run("go to the far counter").ok);
  const double from = kitchen_->sim().state().base.x;
  const auto o = run("pick up the jalapeno chips");
  ASSERT_TRUE(o.ok) << o.reason;
  EXPECT_GT(kitchen_->sim().state().base.x - from, 0.3);
  EXPECT_EQ(kitchen_->sim().held(), "jalapeno chips");
}

TEST_F(SkillFamilies, PickFailsWithTheHandFull) {
  ASSERT_TRUE(run("find a coke can").ok);
  ASSERT_TRUE(run("pick up the coke can").ok);
  const auto o = run("pick up the pepsi can");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the gripper already holds the coke can");
  EXPECT_TRUE(o.refused) << "what is held decides it: the same state refuses again";
}

TEST_F(SkillFamilies, PickFailsForAnObjectElsewhere) {
  const auto o = run("pick up the orange");
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.reason.find("not within reach (it is at the table"), std::string::npos) << o.reason;
  EXPECT_FALSE(o.refused) << "reach depends on where the base stands, not on the symbolic state alone";
}

TEST_F(SkillFamilies, PickFromTheClosedDrawerIsRefusedBeforeAnyMotion) {
  kitchen_->place("sponge", "drawer");  // the drawer starts closed
  ASSERT_TRUE(run("find a sponge").ok);
  const auto o = run("pick up the sponge");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the sponge is in the closed drawer");
  EXPECT_TRUE(o.refused) << "the drawer's state decides it";
  EXPECT_EQ(o.duration, 0.0);
  ASSERT_TRUE(run("open the drawer").ok);
  ASSERT_TRUE(run("find a sponge").ok);
  const auto opened = run("pick up the sponge");
  EXPECT_TRUE(opened.ok) << opened.reason;
}

TEST_F(SkillFamilies, PutDownFailsWithoutTheObject) {
  const auto o = run("put down the apple");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the gripper holds nothing");
  EXPECT_TRUE(o.refused);
  EXPECT_EQ(o.duration, 0.0);
}

TEST_F(SkillFamilies, DrawerFailsWhenAlreadyInThatState) {
  const auto o = run("close the drawer");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the drawer is already closed");
  EXPECT_TRUE(o.refused);
}

TEST_F(SkillFamilies, DrawerFailsFromAcrossTheKitchen) {
  ASSERT_TRUE(run("go to the table").ok);
  const auto o = run("open the drawer");
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.reason.find("out of reach from here"), std::string::npos) << o.reason;
  EXPECT_FALSE(o.refused) << "the distance to the handle decides it, which a place does not fix";
}

TEST_F(SkillFamilies, DoneDoesNothing) {
  const auto before = kitchen_->symbolic();
  const auto o = run("done");
  EXPECT_TRUE(o.ok);
  EXPECT_EQ(o.duration, 0.0);
  EXPECT_EQ(kitchen_->symbolic(), before);
}

TEST_F(SkillFamilies, WithNoiseAGraspSometimesSlips) {
  int slipped = 0, held = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    sim::Kitchen k(shipped_robot(), shipped_scene(), seed);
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

// From some of the poses the base stops at, pulling the handle straight folds the forearm onto
// the wrist (14 stops of these 200): the skill lets go, stands anew and pulls once more.
TEST_F(SkillFamilies, WithNoiseTheDrawerOpensFromAlmostEveryStop) {
  int blocked = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    sim::Kitchen k(shipped_robot(), shipped_scene(), seed);
    k.noise.enabled = true;
    k.stand_at("close counter");
    const auto o = registry_->at("open the drawer").execute(k);
    EXPECT_EQ(o.ok, k.drawer_open("drawer")) << "seed " << seed << ": " << o.reason;
    if (o.reason.starts_with("cannot pull the drawer open")) ++blocked;
  }
  EXPECT_LE(blocked, 2);
}

// The base stops a little off, and from some of those poses the arm cannot back straight
// off the handle it has just pulled or pushed; the base then backs away along the slide. The
// skill must let go of the handle either way, and report the drawer as worked exactly when it
// was.
TEST_F(SkillFamilies, WithNoiseADrawerSkillSaysWhetherItWorkedTheDrawer) {
  const Eigen::VectorXd& tucked = shipped_robot().arm_pose("tucked");
  const auto& approach = shipped_scene().drawers().front().approach;
  int worked = 0, backed_away = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    sim::Kitchen k(shipped_robot(), shipped_scene(), seed);
    k.noise.enabled = true;
    for (const bool open : {true, false}) {
      const auto o = registry_->at(open ? "open the drawer" : "close the drawer").execute(k);
      EXPECT_EQ(o.ok, k.drawer_open("drawer") == open) << "seed " << seed << ": " << o.reason;
      if (o.ok) {
        ++worked;
        EXPECT_LT((shipped_robot().arm->extract(k.sim().state().q) - tucked).cwiseAbs().maxCoeff(), 1e-6)
            << "seed " << seed;
        const auto& base = k.sim().state().base;
        if (std::hypot(base.x - approach.x, base.y - approach.y) > 0.7 * skills::kApproachDistance) ++backed_away;
      }
      if (!k.drawer_open("drawer")) break;
    }
  }
  EXPECT_GT(worked, 75);
  EXPECT_GT(backed_away, 0);  // the test saw the base back away
}

}  // namespace
