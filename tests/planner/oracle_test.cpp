// The oracle: shortest plans under ideal effects, every correct next skill, SayCan's habit of
// finding an object before picking it up, and the bounds of the search.
#include "planner/oracle.hpp"
#include "planner/benchmark_file.hpp"
#include "skills/builtin_skills.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

using namespace saycan;
using saycan::test::shipped_scene;
using Texts = std::vector<std::string>;

namespace {

class OracleTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new skills::SkillRegistry();
    skills::register_builtin_skills(*registry_, shipped_scene());
  }
  static void TearDownTestSuite() { delete registry_; }

  static planner::SuccessPredicate goal(const std::string& text) {
    const auto json = nlohmann::json::parse(text);
    return planner::SuccessPredicate::parse(sim::JsonReader(json, "test"), shipped_scene());
  }
  planner::OracleAnswer solve(const std::string& predicate) {
    const auto answer = planner::Oracle(*registry_).solve(state_, goal(predicate));
    EXPECT_TRUE(answer) << predicate;
    return answer.value_or(planner::OracleAnswer{});
  }

  static skills::SkillRegistry* registry_;
  sim::SymbolicState state_ = planner::scene_state(shipped_scene());
};

skills::SkillRegistry* OracleTest::registry_ = nullptr;

TEST_F(OracleTest, BringsASnackFromTheFarCounter) {
  state_.robot_at = "table";
  const auto a = solve(R"({"at": ["kettle chips", "user"]})");
  EXPECT_EQ(a.length, 4);
  EXPECT_EQ(a.next, (Texts{"find a kettle chips", "go to the far counter"}));
  EXPECT_EQ(a.plan, (Texts{"find a kettle chips", "pick up the kettle chips", "go to the user",
                           "put down the kettle chips", "done"}));
}

TEST_F(OracleTest, FindsWhatItPicksUpEvenWhereItStands) {
  // The robot starts at the close counter, beside the coke can.
  const auto a = solve(R"({"at": ["coke can", "user"]})");
  EXPECT_EQ(a.length, 3);
  EXPECT_EQ(a.next, (Texts{"find a coke can", "pick up the coke can"}));
  EXPECT_EQ(a.plan,
            (Texts{"find a coke can", "pick up the coke can", "go to the user", "put down the coke can", "done"}));
}

TEST_F(OracleTest, AnyObjectOfTheCategoryWill) {
  state_.robot_at = "user";
  const auto a = solve(R"({"some": {"category": "fruit", "at": "user"}})");
  EXPECT_EQ(a.length, 4);
  EXPECT_EQ(a.next,
            (Texts{"find an apple", "find an orange", "find a lime", "go to the close counter", "go to the table"}));
  EXPECT_EQ(a.plan, (Texts{"find an apple", "pick up the apple", "go to the user", "put down the apple", "done"}));
}

TEST_F(OracleTest, WhatIsHeldIsPutDownFirst) {
  state_.robot_at = "table";
  state_.holding = "sponge";
  state_.objects["sponge"] = "gripper";
  const auto a = solve(R"({"at": ["orange", "trash can"]})");
  EXPECT_EQ(a.length, 4);
  EXPECT_EQ(a.next, (Texts{"put down the sponge"}));
  EXPECT_EQ(a.plan, (Texts{"put down the sponge", "find an orange", "pick up the orange", "go to the trash can",
                           "put down the orange", "done"}));
}

TEST_F(OracleTest, TheDrawerOpensBeforeAndClosesAfter) {
  const auto a = solve(R"({"all": [{"at": ["energy bar", "drawer"]}, {"drawer": "closed"}]})");
  EXPECT_EQ(a.length, 4);
  EXPECT_EQ(a.next, (Texts{"open the drawer"}));
  EXPECT_EQ(a.plan, (Texts{"open the drawer", "find an energy bar", "pick up the energy bar", "put down the energy bar",
                           "close the drawer", "done"}));
}

TEST_F(OracleTest, DoneWhenTheGoalHolds) {
  const auto a = solve(R"({"robot_at": "close counter"})");
  EXPECT_EQ(a.length, 0);
  EXPECT_EQ(a.next, (Texts{"done"}));
  EXPECT_EQ(a.plan, (Texts{"done"}));
}

TEST_F(OracleTest, TwoObjectsOneAfterTheOther) {
  const auto a = solve(R"({"count": {"category": "drink", "at": "trash can", "min": 2}})");
  EXPECT_EQ(a.length, 7);
  EXPECT_EQ(a.plan, (Texts{"find a coke can", "pick up the coke can", "go to the trash can", "put down the coke can",
                           "find a pepsi can", "pick up the pepsi can", "go to the trash can", "put down the pepsi can",
                           "done"}));
}

TEST_F(OracleTest, NothingBeyondTheBounds) {
  planner::OracleOptions short_plans;
  short_plans.max_length = 3;
  state_.robot_at = "table";
  EXPECT_FALSE(planner::Oracle(*registry_, short_plans).solve(state_, goal(R"({"at": ["kettle chips", "user"]})")));
  EXPECT_TRUE(planner::Oracle(*registry_).solve(state_, goal(R"({"at": ["kettle chips", "user"]})")));
  planner::OracleOptions few_states;
  few_states.max_states = 5;
  EXPECT_FALSE(planner::Oracle(*registry_, few_states).solve(state_, goal(R"({"at": ["kettle chips", "user"]})")));
  // Nothing can be at two places at once.
  EXPECT_FALSE(planner::Oracle(*registry_)
                   .solve(state_, goal(R"({"all": [{"at": ["apple", "user"]}, {"at": ["apple", "table"]}]})")));
}

TEST_F(OracleTest, EveryPlanStepIsACorrectNextStepWhereItIsTaken) {
  state_.robot_at = "far counter";
  const auto g = goal(R"({"all": [{"at": ["lime", "user"]}, {"at": ["rice chips", "table"]}]})");
  const planner::Oracle oracle(*registry_);
  const auto a = oracle.solve(state_, g);
  ASSERT_TRUE(a);
  sim::SymbolicState s = state_;
  for (const auto& step : a->plan) {
    const auto here = oracle.solve(s, g);
    ASSERT_TRUE(here);
    EXPECT_NE(std::find(here->next.begin(), here->next.end(), step), here->next.end()) << step;
    ASSERT_TRUE(registry_->at(step).apply_ideal(s)) << step;
  }
  EXPECT_TRUE(g.holds(s));
}

TEST(OracleRegistry, NeedsDone) {
  skills::SkillRegistry empty;
  EXPECT_THROW(planner::Oracle{empty}, std::out_of_range);
}

}  // namespace
