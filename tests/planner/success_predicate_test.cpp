// Success predicates: every form of docs/architecture.md read and evaluated, the objects (and for
// `did`, the skills) each one is about, and errors that name the field at fault.
#include "planner/success_predicate.hpp"
#include "planner/benchmark_error.hpp"
#include "planner/benchmark_file.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

using namespace saycan;
using planner::SuccessPredicate;
using saycan::test::shipped_scene;

namespace {

SuccessPredicate parse(const std::string& text) {
  const auto json = nlohmann::json::parse(text);
  return SuccessPredicate::parse(sim::JsonReader(json, "test.jsonl:3", "success"), shipped_scene());
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const planner::BenchmarkError& e) {
    return e.what();
  }
  return "no error";
}

class SuccessPredicateTest : public ::testing::Test {
 protected:
  sim::SymbolicState state_ = planner::scene_state(shipped_scene());
};

TEST_F(SuccessPredicateTest, AtAnObjectsPlace) {
  const auto p = parse(R"({"at": ["apple", "user"]})");
  EXPECT_FALSE(p.holds(state_));
  state_.objects["apple"] = "user";
  EXPECT_TRUE(p.holds(state_));
  EXPECT_EQ(p.objects(), (std::set<std::string>{"apple"}));
}

TEST_F(SuccessPredicateTest, InTheGripperAndInTheDrawer) {
  state_.objects["sponge"] = "drawer";
  EXPECT_TRUE(parse(R"({"at": ["sponge", "drawer"]})").holds(state_));
  state_.objects["apple"] = "gripper";
  state_.holding = "apple";
  EXPECT_TRUE(parse(R"({"at": ["apple", "gripper"]})").holds(state_));
  EXPECT_TRUE(parse(R"({"holding": "apple"})").holds(state_));
  EXPECT_FALSE(parse(R"({"holding": null})").holds(state_));
}

TEST_F(SuccessPredicateTest, RobotAndDrawer) {
  EXPECT_TRUE(parse(R"({"robot_at": "close counter"})").holds(state_));
  EXPECT_FALSE(parse(R"({"robot_at": "table"})").holds(state_));
  EXPECT_TRUE(parse(R"({"drawer": "closed"})").holds(state_));
  state_.drawers_open["drawer"] = true;
  EXPECT_TRUE(parse(R"({"drawer": "open"})").holds(state_));
  EXPECT_TRUE(parse(R"({"holding": null})").holds(state_));
  EXPECT_TRUE(parse(R"({"holding": null})").objects().empty());
}

TEST_F(SuccessPredicateTest, SomeAndCountOfACategory) {
  const auto some = parse(R"({"some": {"category": "snack", "at": "user"}})");
  const auto two = parse(R"({"count": {"category": "drink", "at": "trash can", "min": 2}})");
  EXPECT_FALSE(some.holds(state_));
  state_.objects["energy bar"] = "user";
  EXPECT_TRUE(some.holds(state_));
  state_.objects["coke can"] = "trash can";
  EXPECT_FALSE(two.holds(state_));
  state_.objects["apple"] = "trash can";  // not a drink
  EXPECT_FALSE(two.holds(state_));
  state_.objects["water bottle"] = "trash can";
  EXPECT_TRUE(two.holds(state_));
  EXPECT_EQ(some.objects().size(), 5u);
  EXPECT_EQ(two.objects().count("tea bottle"), 1u);
}

TEST_F(SuccessPredicateTest, Combinations) {
  const auto p =
      parse(R"({"all": [{"at": ["apple", "table"]}, {"any": [{"robot_at": "user"}, {"not": {"drawer": "closed"}}]}]})");
  EXPECT_FALSE(p.holds(state_));
  state_.objects["apple"] = "table";
  EXPECT_FALSE(p.holds(state_));
  state_.drawers_open["drawer"] = true;
  EXPECT_TRUE(p.holds(state_));
  state_.drawers_open["drawer"] = false;
  state_.robot_at = "user";
  EXPECT_TRUE(p.holds(state_));
}

TEST_F(SuccessPredicateTest, HoldingSomethingIsAboutEveryObject) {
  const auto p = parse(R"({"not": {"holding": null}})");
  EXPECT_EQ(p.objects().size(), shipped_scene().objects().size());
  EXPECT_FALSE(p.holds(state_));
  state_.holding = "lime";
  EXPECT_TRUE(p.holds(state_));
}

TEST_F(SuccessPredicateTest, DidHoldsOnlyWhenThatSkillSucceededInTheRun) {
  const auto p = parse(R"({"all": [{"did": "wipe the table"}, {"robot_at": "table"}]})");
  EXPECT_EQ(p.skills(), (std::set<std::string>{"wipe the table"}));
  EXPECT_TRUE(p.objects().empty());
  state_.robot_at = "table";
  EXPECT_FALSE(p.holds(state_));
  EXPECT_FALSE(p.holds(state_, {"go to the table", "wipe the tables"}));
  EXPECT_TRUE(p.holds(state_, {"go to the table", "wipe the table"}));
  state_.robot_at = "user";
  EXPECT_FALSE(p.holds(state_, {"wipe the table"}));
  EXPECT_TRUE(parse(R"({"not": {"did": "sweep the floor"}})").holds(state_, {"wipe the table"}));
  EXPECT_FALSE(parse(R"({"not": {"did": "sweep the floor"}})").holds(state_, {"sweep the floor"}));
}

TEST_F(SuccessPredicateTest, ErrorsNameTheLineAndTheField) {
  EXPECT_EQ(error_of(R"({"did": ["wave to the user"]})"), "test.jsonl:3: success.did: expected a skill's text");
  EXPECT_EQ(error_of(R"({"did": " "})"), "test.jsonl:3: success.did: expected a skill's text");
  EXPECT_EQ(error_of(R"({"at": ["aple", "user"]})")
                .rfind("test.jsonl:3: success.at[0]: unknown object 'aple' (objects: coke can, ", 0),
            0u)
      << error_of(R"({"at": ["aple", "user"]})");
  EXPECT_EQ(error_of(R"({"all": [{"robot_at": "table"}, {"at": ["apple", "sink"]}]})")
                .rfind("test.jsonl:3: success.all[1].at[1]: unknown place 'sink' (places: ", 0),
            0u);
  EXPECT_EQ(error_of(R"({"robot_at": "drawer"})").rfind("test.jsonl:3: success.robot_at: unknown location 'drawer'", 0),
            0u);
  EXPECT_EQ(
      error_of(R"({"some": {"category": "veg", "at": "user"}})")
          .rfind(
              "test.jsonl:3: success.some.category: unknown category 'veg' (categories: drink, fruit, snack, cleaning)",
              0),
      0u);
  EXPECT_EQ(error_of(R"({"at": "apple"})"), "test.jsonl:3: success.at: expected [\"object\", \"place\"]");
  EXPECT_EQ(
      error_of(R"({"on": ["apple", "table"]})").rfind("test.jsonl:3: success: unknown predicate 'on' (known: ", 0), 0u);
  EXPECT_EQ(error_of(R"({"at": ["apple", "table"], "robot_at": "table"})")
                .rfind("test.jsonl:3: success: expected a predicate: an object with one key", 0),
            0u);
  EXPECT_EQ(error_of(R"([])").rfind("test.jsonl:3: success: expected a predicate", 0), 0u);
  EXPECT_EQ(error_of(R"({"drawer": "ajar"})"),
            "test.jsonl:3: success.drawer: expected \"open\" or \"closed\", got 'ajar'");
  EXPECT_EQ(error_of(R"({"holding": 3})"), "test.jsonl:3: success.holding: expected a string");
  EXPECT_EQ(error_of(R"({"any": []})"), "test.jsonl:3: success.any: expected a non-empty array of predicates");
  EXPECT_EQ(error_of(R"({"not": {"robot_at": "sofa"}})")
                .rfind("test.jsonl:3: success.not.robot_at: unknown location 'sofa'", 0),
            0u);
  EXPECT_EQ(error_of(R"({"some": {"category": "fruit", "at": "user", "min": 2}})"),
            "test.jsonl:3: success.some: unknown key 'min' (known: category, at)");
  EXPECT_EQ(error_of(R"({"count": {"category": "fruit", "at": "user"}})"),
            "test.jsonl:3: success.count: missing key 'min'");
  EXPECT_EQ(error_of(R"({"count": {"category": "fruit", "at": "user", "min": 1.5}})"),
            "test.jsonl:3: success.count.min: expected a whole number of at least 1");
  EXPECT_EQ(error_of(R"({"count": {"category": "fruit", "at": "user", "min": 4}})"),
            "test.jsonl:3: success.count.min: the category has only 3 objects (apple, orange, lime)");
}

}  // namespace
