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

SuccessPredicate snack_at_user() {
  const nlohmann::json j = nlohmann::json::parse(R"({"some": {"category": "snack", "at": "user"}})");
  return SuccessPredicate::parse(sim::JsonReader(j, "test"), shipped_scene());
}

TEST(BenchmarkRun, IdealEffectsFollowTheChosenSkillsWhateverTheirOutcome) {
  const auto start = scene_state(shipped_scene());
  const auto goal = snack_at_user();
  // A failed grasp tried again: under ideal effects the first succeeds and the second is
  // impossible (the gripper is full), which changes nothing.
  EXPECT_TRUE(ideal_effects_reach(steps_of({{"find a kettle chips", true}, {"pick up the kettle chips", false}, {"pick up the kettle chips", true},
                                            {"go to the user", true}, {"put down the kettle chips", true}, {"done", true}}),
                                  start, kitchen_skills(), goal));
  EXPECT_FALSE(ideal_effects_reach(steps_of({{"find a kettle chips", true}, {"pick up the kettle chips", true}, {"go to the user", true}}), start,
                                   kitchen_skills(), goal));
  EXPECT_FALSE(ideal_effects_reach(steps_of({{"go to the user", true}, {"put down the kettle chips", true}}), start, kitchen_skills(), goal));
}

TEST(BenchmarkRun, EachInstructionDrawsItsOwnNoiseInEveryRun) {
  EXPECT_EQ(run_seed("long-01", 5), run_seed("long-01", 5));
  EXPECT_NE(run_seed("long-01", 5), run_seed("long-02", 5));
  EXPECT_NE(run_seed("long-01", 5), run_seed("long-01", 6));
  EXPECT_NE(run_seed("long-01", 1), run_seed("long-01", 1 + (1ULL << 32)));
  // Pinned: the published benchmark figures depend on it.
  EXPECT_EQ(run_seed("long-01", 1), 12125909176338177532ull);
}

TEST(BenchmarkRun, SetsUpTheInitialStateAndJudgesTheRealEnd) {
  const auto instructions = read_benchmark(SAYCAN_BENCH_DIR "/instructions.jsonl", shipped_scene());
  const auto held = std::find_if(instructions.begin(), instructions.end(), [](const BenchmarkInstruction& b) { return b.initial.holding.has_value(); });
  ASSERT_NE(held, instructions.end());
  PlannerOptions options;
  options.step_limit = 2;
  Planner planner({&test::random_language_model(), 1}, test::shipped_affordance(kitchen_skills()), kitchen_skills(), options);
  const auto outcome = run_benchmark_instruction(planner, kitchen_skills(), shipped_robot(), shipped_scene(), *held, 3);
  ASSERT_FALSE(outcome.run.steps.empty());
  EXPECT_EQ(outcome.exec_success, held->success.holds(outcome.run.final_state));
  if (outcome.run.end != RunEnd::done) {
    EXPECT_FALSE(outcome.plan_success);
  }
  // The first step was decided in the instruction's state: holding what it says.
  const auto& rows = outcome.run.steps.front().rows;
  const auto put_down = std::find_if(rows.begin(), rows.end(), [&](const ScoreRow& r) { return r.skill == "put down the " + *held->initial.holding; });
  ASSERT_NE(put_down, rows.end());
  EXPECT_GT(put_down->affordance, 0.5);
}

}  // namespace
}  // namespace saycan::planner
