#include "planner/failure_memory.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace saycan::planner {
namespace {

sim::SymbolicState at_counter() {
  sim::SymbolicState s;
  s.robot_at = "close counter";
  s.objects = {{"apple", "table"}, {"sponge", "close counter"}};
  s.drawers_open = {{"drawer", false}};
  return s;
}

TEST(FailureMemory, OneFailureHalvesVAndTwoRuleTheSkillOut) {
  EXPECT_DOUBLE_EQ(value_after_failures(0.8, 0), 0.8);
  EXPECT_DOUBLE_EQ(value_after_failures(0.8, 1), 0.4);  // Beta(0.8, 0.2) after one failure: 0.8 / 2
  EXPECT_EQ(value_after_failures(0.8, 2), 0.0);
  EXPECT_EQ(value_after_failures(1.0, 3), 0.0);
  EXPECT_THROW(value_after_failures(0.8, -1), std::invalid_argument);
}

TEST(FailureMemory, ForgetsWhatFailedOnceTheRobotHasActed) {
  FailureMemory memory;
  const auto state = at_counter();
  memory.record(state, "pick up the sponge");
  memory.record(state, "pick up the sponge");
  memory.forget();
  EXPECT_EQ(memory.failures(state, "pick up the sponge"), 0);
  memory.record(state, "pick up the sponge");
  EXPECT_EQ(memory.failures(state, "pick up the sponge"), 1);
}

TEST(FailureMemory, CountsPerSkillAndExactState) {
  FailureMemory memory;
  const auto state = at_counter();
  EXPECT_EQ(memory.failures(state, "pick up the sponge"), 0);
  memory.record(state, "pick up the sponge");
  EXPECT_EQ(memory.failures(state, "pick up the sponge"), 1);
  EXPECT_EQ(memory.failures(state, "pick up the apple"), 0);
  memory.record(state, "pick up the sponge");
  EXPECT_EQ(memory.failures(state, "pick up the sponge"), 2);

  // Any part of the state that differs is another state, with nothing seen there yet.
  auto moved = state;
  moved.robot_at = "table";
  auto holding = state;
  holding.holding = "apple";
  auto object_elsewhere = state;
  object_elsewhere.objects["apple"] = "far counter";
  auto drawer_open = state;
  drawer_open.drawers_open["drawer"] = true;
  auto between = state;
  between.robot_at.reset();
  for (const auto& other : {moved, holding, object_elsewhere, drawer_open, between}) {
    EXPECT_EQ(memory.failures(other, "pick up the sponge"), 0) << other.to_json().dump();
  }
  // Coming back to the state finds what was seen there.
  EXPECT_EQ(memory.failures(at_counter(), "pick up the sponge"), 2);
}

TEST(FailureMemory, ARefusalIsRememberedBesideTheCount) {
  FailureMemory memory;
  const auto state = at_counter();
  memory.record(state, "pick up the orange");
  EXPECT_FALSE(memory.refused(state, "pick up the orange"));
  memory.record(state, "put down the apple", /*refused=*/true);
  EXPECT_TRUE(memory.refused(state, "put down the apple"));
  EXPECT_EQ(memory.failures(state, "put down the apple"), 1);
  auto holding = state;
  holding.holding = "apple";
  EXPECT_FALSE(memory.refused(holding, "put down the apple")) << "another state may allow it";
}

TEST(FailureMemory, ARefusalOutlastsTheStepsThatSucceed) {
  FailureMemory memory;
  const auto state = at_counter();
  memory.record(state, "pick up the orange");
  memory.record(state, "put down the apple", /*refused=*/true);
  memory.forget();  // a step succeeded and left the symbolic state as it was
  EXPECT_EQ(memory.failures(state, "pick up the orange"), 0) << "a failure may go otherwise from a new pose";
  EXPECT_TRUE(memory.refused(state, "put down the apple")) << "the same state refuses again";
  auto holding = state;
  holding.holding = "apple";
  EXPECT_FALSE(memory.refused(holding, "put down the apple"));
}

}  // namespace
}  // namespace saycan::planner
