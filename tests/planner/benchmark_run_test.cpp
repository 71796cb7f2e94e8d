#include "planner/benchmark_run.hpp"
#include "planner_fixture.hpp"

#include <gtest/gtest.h>

namespace saycan::planner {
namespace {

using saycan::test::shipped_robot;
using saycan::test::shipped_scene;
using test::kitchen_skills;

std::vector<StepRecord> steps_of(const std::vector<std::pair<std::string, bool>>& chosen) {
  std::vector<StepRecord> out;
  for (const auto& [skill, ok] : chosen) {
    StepRecord s;
    s.index = static_cast<int>(out.size()) + 1;
    s.chosen = skill;
    s.ok = ok;
    out.push_back(s);
  }
  return out;
}

// A benchmark line in the shipped kitchen as it is built, its success predicate given as JSON.
BenchmarkInstruction line(const std::string& id, const std::string& instruction, const char* success) {
  return {id,    "nl_single",
          "",    instruction,
          {},    SuccessPredicate::parse(sim::JsonReader(nlohmann::json::parse(success), "test"), shipped_scene()),
          "test"};
}

SuccessPredicate snack_at_user() {
  const nlohmann::json j = nlohmann::json::parse(R"({"some": {"category": "snack", "at": "user"}})");
  return SuccessPredicate::parse(sim::JsonReader(j, "test"), shipped_scene());
}

TEST(BenchmarkRun, IdealEffectsFollowTheChosenSkillsWhateverTheirOutcome) {
  const auto start = scene_state(shipped_scene());
  const auto goal = snack_at_user();
  // A failed grasp tried again: under ideal effects the first succeeds and the second is
  // impossible (the gripper is full), which changes nothing.
  EXPECT_TRUE(ideal_effects_reach(steps_of({{"find a kettle chips", true},
                                            {"pick up the kettle chips", false},
                                            {"pick up the kettle chips", true},
                                            {"go to the user", true},
                                            {"put down the kettle chips", true},
                                            {"done", true}}),
                                  start, kitchen_skills(), goal));
  EXPECT_FALSE(ideal_effects_reach(
      steps_of({{"find a kettle chips", true}, {"pick up the kettle chips", true}, {"go to the user", true}}), start,
      kitchen_skills(), goal));
  EXPECT_FALSE(ideal_effects_reach(steps_of({{"go to the user", true}, {"put down the kettle chips", true}}), start,
                                   kitchen_skills(), goal));
}

TEST(BenchmarkRun, CountsARetryOfASkillThatFailedTwiceFromTheSameState) {
  const auto start = scene_state(shipped_scene());
  auto at_table = start;
  at_table.robot_at = "table";
  const ObservedStep failed{start, "pick up the apple", false, start};
  const ObservedStep moved{start, "go to the table", true, at_table};
  const ObservedStep moved_back{at_table, "go to the close counter", true, start};
  EXPECT_FALSE(retries_a_twice_failed_skill({}));
  EXPECT_FALSE(retries_a_twice_failed_skill({failed, failed}));  // one retry is allowed
  EXPECT_TRUE(retries_a_twice_failed_skill({failed, failed, failed}));
  EXPECT_TRUE(retries_a_twice_failed_skill({failed, failed, {start, "pick up the apple", true, at_table}}));
  // From another state it is another try.
  EXPECT_FALSE(retries_a_twice_failed_skill({failed, failed, moved, {at_table, "pick up the apple", false, at_table}}));
  // A step that succeeded in between acted on the world (finding the apple again drives up to it
  // anew): the failures before it were from another state, though the symbolic one reads the same.
  const ObservedStep found_again{start, "find an apple", true, start};
  EXPECT_FALSE(retries_a_twice_failed_skill({failed, failed, found_again, failed}));
  EXPECT_FALSE(retries_a_twice_failed_skill({failed, moved, moved_back, failed, failed}));
  EXPECT_TRUE(retries_a_twice_failed_skill({failed, found_again, failed, failed, failed}));
  // A failure that changed the state is not one from an unchanged state.
  const ObservedStep failed_and_moved{start, "pick up the apple", false, at_table};
  EXPECT_FALSE(retries_a_twice_failed_skill({failed_and_moved, moved_back, failed_and_moved, moved_back, failed}));
  // Another skill's failures are its own.
  EXPECT_FALSE(retries_a_twice_failed_skill({failed, failed, {start, "pick up the lime", false, start}}));
}

TEST(BenchmarkRun, TalliesRetriesAndRunsEndedRightAfterAFailure) {
  FailureTally tally;
  BenchmarkOutcome clean;
  clean.run.steps = steps_of({{"find an apple", true}, {"done", true}});
  clean.run.end = RunEnd::done;
  BenchmarkOutcome after_failure = clean;
  after_failure.run.steps = steps_of({{"pick up the apple", false}, {"done", true}});
  BenchmarkOutcome retried = clean;
  retried.retried_twice_failed = true;
  for (const auto* o : {&clean, &after_failure, &retried, &after_failure}) tally.add(*o);
  EXPECT_EQ(tally.retried_twice_failed, 1);
  EXPECT_EQ(tally.ended_after_failure, 2);
  EXPECT_EQ(tally.json(), nlohmann::json({{"retried_twice_failed_runs", 1}, {"ended_after_failure_runs", 2}}));
  EXPECT_EQ(tally.text(),
            "runs that retried a skill failed twice from the same state: 1; ended right after a failed step: 2");
}

TEST(BenchmarkRun, EachInstructionDrawsItsOwnNoiseInEveryRun) {
  EXPECT_EQ(run_seed("long-01", 5), run_seed("long-01", 5));
  EXPECT_NE(run_seed("long-01", 5), run_seed("long-02", 5));
  EXPECT_NE(run_seed("long-01", 5), run_seed("long-01", 6));
  EXPECT_NE(run_seed("long-01", 1), run_seed("long-01", 1 + (1ULL << 32)));
  // Pinned: the published benchmark figures depend on it.
  EXPECT_EQ(run_seed("long-01", 1), 12125909176338177532ull);
}

TEST(BenchmarkRun, SetsUpTheInitialState) {
  const auto instructions = read_benchmark(SAYCAN_BENCH_DIR "/instructions.jsonl", shipped_scene());
  const auto held = std::find_if(instructions.begin(), instructions.end(),
                                 [](const BenchmarkInstruction& b) { return b.initial.holding.has_value(); });
  ASSERT_NE(held, instructions.end());
  PlannerOptions options;
  options.step_limit = 2;
  Planner planner({&test::random_language_model(), 1}, test::shipped_affordance(kitchen_skills()), kitchen_skills(),
                  options);
  int seen = 0;
  const auto outcome = run_benchmark_instruction(planner, kitchen_skills(), shipped_robot(), shipped_scene(), *held, 3,
                                                 [&](const StepRecord&) { ++seen; });
  ASSERT_FALSE(outcome.run.steps.empty());
  EXPECT_EQ(seen, static_cast<int>(outcome.run.steps.size())) << "the caller's on_step sees every step";
  EXPECT_FALSE(outcome.retried_twice_failed);
  // The first step was decided in the instruction's state: holding what it says.
  const auto& rows = outcome.run.steps.front().rows;
  const auto put_down = std::find_if(
      rows.begin(), rows.end(), [&](const ScoreRow& r) { return r.skill == "put down the " + *held->initial.holding; });
  ASSERT_NE(put_down, rows.end());
  EXPECT_GT(put_down->affordance, 0.5);
}

// Each outcome below is known from the request alone: the robot starts at the close counter, and
// "go to the table" is one step and then done.
TEST(BenchmarkRun, JudgesThePlanAndTheRealEndApart) {
  const auto* model = test::shipped_language_model();
  if (model == nullptr) GTEST_SKIP() << "models/saycan-lm.gguf is not there yet";
  Planner planner({model, 1}, test::shipped_affordance(kitchen_skills()), kitchen_skills());
  const auto run = [&](Planner& p, const BenchmarkInstruction& instruction) {
    return run_benchmark_instruction(p, kitchen_skills(), shipped_robot(), shipped_scene(), instruction, 1);
  };

  const auto reached = run(planner, line("to-table", "go to the table", R"({"robot_at": "table"})"));
  ASSERT_EQ(reached.run.end, RunEnd::done) << reached.run.message;
  EXPECT_EQ(reached.run.final_state.robot_at, "table");
  EXPECT_TRUE(reached.plan_success);
  EXPECT_TRUE(reached.exec_success);

  // Done, but where the line's predicate does not ask: neither the plan nor the end succeeds.
  const auto elsewhere = run(planner, line("to-table", "go to the table", R"({"robot_at": "trash can"})"));
  ASSERT_EQ(elsewhere.run.end, RunEnd::done) << elsewhere.run.message;
  EXPECT_FALSE(elsewhere.plan_success);
  EXPECT_FALSE(elsewhere.exec_success);

  // At the table after its one step, but stopped before "done": the kitchen is where the line
  // asks, yet a plan that never ended is no plan success.
  PlannerOptions one_step;
  one_step.step_limit = 1;
  Planner stopped_planner({model, 1}, test::shipped_affordance(kitchen_skills()), kitchen_skills(), one_step);
  const auto stopped = run(stopped_planner, line("to-table", "go to the table", R"({"robot_at": "table"})"));
  ASSERT_EQ(stopped.run.end, RunEnd::step_limit) << stopped.run.message;
  EXPECT_EQ(stopped.run.final_state.robot_at, "table");
  EXPECT_FALSE(stopped.plan_success);
  EXPECT_TRUE(stopped.exec_success);
}

}  // namespace
}  // namespace saycan::planner
