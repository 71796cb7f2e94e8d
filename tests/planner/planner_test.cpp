#include "planner/planner.hpp"
#include "planner/benchmark_run.hpp"
#include "planner/run_json.hpp"
#include "planner_fixture.hpp"

#include <gtest/gtest.h>
#include <algorithm>

#include <atomic>

namespace saycan::planner {
namespace {

using saycan::test::shipped_robot;
using saycan::test::shipped_scene;
using test::kitchen_skills;
using test::random_language_model;
using test::shipped_affordance;
using test::some_skills;

struct Loop {
  explicit Loop(skills::SkillRegistry r, PlannerOptions options = {})
      : registry(std::move(r)),
        planner({&random_language_model(), 1}, shipped_affordance(registry), registry, options) {}
  skills::SkillRegistry registry;
  Planner planner;
};

PlannerOptions with(int step_limit, int max_repeats, double floor) {
  PlannerOptions o;
  // The random model's summed log-probs favour the shortest text, "done", above all; by the
  // mean per token its choices spread over the skills.
  o.likelihood = SkillLikelihood::text_mean;
  o.step_limit = step_limit;
  o.max_repeats = max_repeats;
  o.floor = floor;
  return o;
}

TEST(Planner, RefusesABadInstructionBeforeAnyStep) {
  Loop loop(kitchen_skills());
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto before = kitchen.symbolic();
  int steps = 0;
  const auto count = [&](const StepRecord&) { ++steps; };
  EXPECT_THROW(loop.planner.run("", kitchen, count), InstructionError);
  EXPECT_THROW(loop.planner.run("   \n", kitchen, count), InstructionError);
  EXPECT_THROW(loop.planner.run(std::string(1001, 'x'), kitchen, count), InstructionError);
  EXPECT_THROW(loop.planner.run("bring me a \xFF snack", kitchen, count), InstructionError);
  EXPECT_EQ(steps, 0);
  EXPECT_EQ(kitchen.symbolic(), before);
  EXPECT_EQ(kitchen.sim().clock(), 0.0);
}

TEST(Planner, EveryStepHasTheWholeTableAndItsTiming) {
  Loop loop(kitchen_skills(), with(3, 2, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  std::vector<int> seen;
  const auto result =
      loop.planner.run("bring me a snack", kitchen, [&](const StepRecord& s) { seen.push_back(s.index); });
  ASSERT_FALSE(result.steps.empty());
  EXPECT_EQ(result.instruction, "bring me a snack");
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const auto& step = result.steps[k];
    EXPECT_EQ(step.index, static_cast<int>(k) + 1);
    ASSERT_EQ(step.rows.size(), kitchen_skills().size());
    double total = 0.0;
    for (std::size_t i = 0; i < step.rows.size(); ++i) {
      EXPECT_EQ(step.rows[i].skill, kitchen_skills().entries()[i].skill->text());
      EXPECT_NEAR(step.rows[i].combined, step.rows[i].excluded ? 0.0 : step.rows[i].lm * step.rows[i].affordance,
                  1e-12);
      total += step.rows[i].lm;
    }
    EXPECT_NEAR(total, 1.0, 1e-9);
    EXPECT_EQ(by_rank(step.rows).front()->skill, step.chosen);
    EXPECT_GT(step.decision_ms, 0.0);
  }
  EXPECT_EQ(seen.size(), result.steps.size());
  EXPECT_EQ(result.final_state, kitchen.symbolic());
}

TEST(Planner, SameInputsChooseTheSameSkills) {
  Loop loop(kitchen_skills(), with(4, 2, 0.0));
  std::vector<std::string> first, second;
  for (auto* out : {&first, &second}) {
    sim::Kitchen kitchen(shipped_robot(), shipped_scene());
    for (const auto& s : loop.planner.run("put the apple on the table", kitchen).steps) out->push_back(s.chosen);
  }
  EXPECT_EQ(first, second);
}

TEST(Planner, StopsAtTheStepLimit) {
  // Without "done" among the skills only the limit ends it.
  Loop loop(some_skills({"go to the table", "go to the user", "go to the far counter"}), with(3, 2, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("walk around", kitchen);
  EXPECT_EQ(result.end, RunEnd::step_limit);
  EXPECT_EQ(result.steps.size(), 3u);
  EXPECT_NE(result.message.find("step limit of 3"), std::string::npos) << result.message;
}

TEST(Planner, EndsWhenItChoosesDone) {
  Loop loop(some_skills({"done"}));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("nothing to do", kitchen);
  EXPECT_EQ(result.end, RunEnd::done);
  ASSERT_EQ(result.steps.size(), 1u);
  EXPECT_EQ(result.steps[0].chosen, "done");
  EXPECT_TRUE(result.steps[0].ok);
}

TEST(Planner, ARepeatedFailureIsWrittenAndThenExcluded) {
  // The orange is at the table, out of the arm's reach from the close counter, so picking it
  // always fails; with only that skill it is tried max_repeats times, then nothing is left.
  Loop loop(some_skills({"pick up the orange"}), with(12, 2, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("pick up the orange", kitchen);
  ASSERT_EQ(result.steps.size(), 2u);
  for (const auto& s : result.steps) {
    EXPECT_EQ(s.chosen, "pick up the orange");
    EXPECT_FALSE(s.ok);
    EXPECT_FALSE(s.reason.empty());
    EXPECT_FALSE(s.rows[0].excluded);
  }
  EXPECT_EQ(result.end, RunEnd::infeasible);
  EXPECT_NE(result.message.find("pick up the orange"), std::string::npos) << result.message;
}

TEST(Planner, AFailureFromAnUnchangedStateHalvesVThenRulesTheSkillOut) {
  // No rule against repeats: only the observed failures stop the pick out of reach.
  Loop loop(some_skills({"pick up the orange"}), with(12, 0, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("pick up the orange", kitchen);
  ASSERT_EQ(result.steps.size(), 2u) << to_json(result).dump(1);
  const ScoreRow& first = result.steps[0].rows[0];
  const ScoreRow& second = result.steps[1].rows[0];
  EXPECT_EQ(first.failures, 0);
  EXPECT_GT(first.affordance, 0.0);
  EXPECT_EQ(second.failures, 1);
  EXPECT_FALSE(second.refused);
  EXPECT_DOUBLE_EQ(second.affordance, first.affordance / 2);  // the same state: the same predicted V, halved
  EXPECT_DOUBLE_EQ(second.combined, second.lm * second.affordance);
  EXPECT_EQ(failure_note(second), "failed here once: V halved");
  EXPECT_EQ(result.end, RunEnd::infeasible);
  EXPECT_NE(result.message.find("right after a failed step (pick up the orange: the orange is not within reach"),
            std::string::npos)
      << result.message;
  const auto j = to_json(result);
  EXPECT_EQ(j.at("steps").at(1).at("scores").at(0).at("failures"), 1);
  EXPECT_EQ(j.at("steps_failed"), 2);
  EXPECT_EQ(j.at("ended_after_failure"), true);
}

TEST(Planner, ASkillThatRefusedIsRuledOutFromThatStateAtOnce) {
  // Nothing is held, so both put downs refuse; each is tried once, not twice as a failure
  // that might go otherwise would be.
  Loop loop(some_skills({"put down the apple", "put down the lime"}), with(12, 0, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("put something down", kitchen);
  ASSERT_EQ(result.steps.size(), 2u) << to_json(result).dump(1);
  EXPECT_NE(result.steps[0].chosen, result.steps[1].chosen);
  const auto first = static_cast<std::size_t>(result.steps[0].chosen == "put down the lime");
  const ScoreRow& again = result.steps[1].rows[first];
  EXPECT_EQ(again.failures, 1);
  EXPECT_TRUE(again.refused);
  EXPECT_EQ(again.affordance, 0.0);
  EXPECT_EQ(again.combined, 0.0);
  EXPECT_EQ(failure_note(again), "refused here: ruled out");
  EXPECT_FALSE(result.steps[1].rows[1 - first].refused);
  EXPECT_EQ(result.end, RunEnd::infeasible);
  EXPECT_NE(result.message.find("the gripper holds nothing"), std::string::npos) << result.message;
  EXPECT_EQ(to_json(result).at("steps").at(1).at("scores").at(first).at("refused"), true);
}

// The planner's failure counts against the states the kitchen went through: at every step each
// skill's count is the number of its earlier failures from that very state that left it as it
// was, and that no step that succeeded has followed, unless they were refusals.
TEST(Planner, FailuresAreRememberedPerStateUntilTheRobotActsAndRefusalsForAsLongAsTheState) {
  // The one move is excluded every other step, so the put downs of nothing get their turns.
  const std::vector<std::string> skills = {"put down the apple", "put down the lime", "go to the table"};
  Loop loop(some_skills(skills), with(10, 1, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  std::vector<sim::SymbolicState> before = {kitchen.symbolic()}, after;
  const auto result = loop.planner.run("put something down somewhere", kitchen, [&](const StepRecord&) {
    after.push_back(kitchen.symbolic());
    before.push_back(after.back());
  });
  ASSERT_FALSE(result.steps.empty());
  const auto& steps = result.steps;
  int lowered = 0, kept = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    for (std::size_t i = 0; i < skills.size(); ++i) {
      int expected = 0;
      for (std::size_t j = 0; j < k; ++j) {
        const auto& s = steps[j];
        if (s.ok || s.chosen != skills[i] || before[j] != before[k] || after[j] != before[j]) continue;
        const bool refused = s.reason == "the gripper holds nothing";
        const bool acted_since = std::any_of(steps.begin() + j + 1, steps.begin() + k, [](auto& t) { return t.ok; });
        expected += refused || !acted_since;
        kept += refused && acted_since;
      }
      EXPECT_EQ(steps[k].rows[i].failures, expected) << "step " << k + 1 << ", " << skills[i];
      lowered += expected > 0;
    }
    const auto& chosen = *by_rank(steps[k].rows).front();
    EXPECT_LT(chosen.failures, 2) << "step " << k + 1 << " retried " << chosen.skill
                                  << " after two failures from the same state";
  }
  EXPECT_GT(lowered, 0) << "no skill failed from one state before another step: the run does not test the memory";
  EXPECT_GT(kept, 0) << "no refusal was followed by a step that succeeded: the run does not test keeping it";
}

TEST(Planner, TheStepLimitMessageSaysHowManyStepsFailed) {
  // The pick of the orange on the table fails from the user's place; it is not a refusal, so
  // each move forgets it and the run wanders to its step limit.
  Loop loop(some_skills({"pick up the orange", "go to the user"}), with(5, 1, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("wander and pick up the orange", kitchen);
  ASSERT_EQ(result.end, RunEnd::step_limit) << result.message;
  const int failed = failed_step_count(result);
  EXPECT_GT(failed, 0) << to_json(result).dump(1);
  EXPECT_NE(result.message.find("step limit of 5; " + std::to_string(failed) + " of its steps failed"),
            std::string::npos)
      << result.message;
  EXPECT_EQ(result.message.find("right after a failed step") != std::string::npos, !result.steps.back().ok)
      << result.message;
}

TEST(Planner, NoSkillIsChosenMoreThanMaxRepeatsInARow) {
  Loop loop(some_skills({"go to the table", "go to the user"}), with(6, 1, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("walk around", kitchen);
  ASSERT_EQ(result.steps.size(), 6u);
  EXPECT_EQ(result.end, RunEnd::step_limit);
  for (std::size_t k = 1; k < result.steps.size(); ++k) {
    EXPECT_NE(result.steps[k].chosen, result.steps[k - 1].chosen) << "step " << k + 1;
    const auto& excluded = result.steps[k].rows[result.steps[k - 1].chosen == "go to the table" ? 0 : 1];
    EXPECT_TRUE(excluded.excluded);
    EXPECT_EQ(excluded.combined, 0.0);
  }
}

TEST(Planner, ReportsInfeasibleWithTheBestCandidatesWhenNothingScoresAboveTheFloor) {
  Loop loop(kitchen_skills(), with(12, 2, 1.0));  // nothing is above 1
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("bring me a snack", kitchen);
  EXPECT_EQ(result.end, RunEnd::infeasible);
  EXPECT_TRUE(result.steps.empty());
  EXPECT_NE(result.message.find("above 1 at step 1"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("p_LM"), std::string::npos) << result.message;
  EXPECT_EQ(kitchen.sim().clock(), 0.0) << "nothing ran";
}

TEST(Planner, CancelStopsBetweenSteps) {
  Loop loop(some_skills({"go to the table", "go to the user", "go to the far counter"}), with(10, 2, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  std::atomic<bool> cancel{false};
  const auto result = loop.planner.run(
      "walk around", kitchen, [&](const StepRecord& s) { cancel = s.index == 2; }, &cancel);
  EXPECT_EQ(result.end, RunEnd::canceled);
  EXPECT_EQ(result.steps.size(), 2u);

  sim::Kitchen fresh(shipped_robot(), shipped_scene());
  const auto none = loop.planner.run("walk around", fresh, {}, &cancel);
  EXPECT_EQ(none.end, RunEnd::canceled);
  EXPECT_TRUE(none.steps.empty());
}

TEST(Planner, AffordanceOnlyModeChoosesWhatCanSucceed) {
  PlannerOptions options = with(1, 2, 0.0);
  options.mode = Mode::affordance_only;
  Loop loop(some_skills({"put down the apple", "go to the table"}), options);
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = loop.planner.run("anything", kitchen);
  ASSERT_EQ(result.steps.size(), 1u);
  EXPECT_EQ(result.steps[0].chosen, "go to the table");
  EXPECT_EQ(result.steps[0].rows[1].combined, result.steps[0].rows[1].affordance);
}

TEST(Planner, RunJsonHoldsEveryStepAndTheFinalState) {
  Loop loop(some_skills({"go to the table", "go to the user"}), with(2, 2, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto j = to_json(loop.planner.run("walk around", kitchen));
  EXPECT_EQ(j.at("instruction"), "walk around");
  EXPECT_EQ(j.at("mode"), "saycan");
  EXPECT_EQ(j.at("done"), false);
  ASSERT_EQ(j.at("steps").size(), 2u);
  for (const auto& step : j.at("steps")) {
    for (const char* key : {"skill", "ok", "reason", "decision_ms", "duration_s", "scores"})
      EXPECT_TRUE(step.contains(key)) << key;
    ASSERT_EQ(step.at("scores").size(), 2u);
    for (const char* key : {"skill", "lm", "affordance", "combined"})
      EXPECT_TRUE(step.at("scores").at(0).contains(key)) << key;
  }
  const auto& state = j.at("final_state");
  for (const char* key : {"robot_at", "holding", "drawer", "objects"}) EXPECT_TRUE(state.contains(key)) << key;
  EXPECT_EQ(state.at("objects").size(), shipped_scene().objects().size());
}

TEST(Planner, ADialogueThatOutgrowsTheContextEndsTheRun) {
  const auto model = test::make_random_language_model(1024);
  const auto registry = some_skills({"go to the table", "go to the user"});
  Planner planner({&model, 1}, shipped_affordance(registry), registry, with(100, 1, 0.0));
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  try {
    planner.run(std::string(990, 'a'), kitchen);
    FAIL() << "a 990-token instruction fit a context of 1024";
  } catch (const InstructionError& e) {
    EXPECT_NE(std::string(e.what()).find("context of 1024 tokens"), std::string::npos) << e.what();
  }
  // The header goes first, then the run ends when even the dialogue alone is too long.
  const auto result = planner.run("walk back and forth", kitchen);
  EXPECT_EQ(result.end, RunEnd::step_limit);
  EXPECT_GT(result.steps.size(), 20u);
  EXPECT_LT(result.steps.size(), 100u);
  EXPECT_NE(result.message.find("no longer fits"), std::string::npos) << result.message;
}

TEST(Planner, ShippedModelBringsASnack) {
  const auto* model = test::shipped_language_model();
  if (model == nullptr) GTEST_SKIP() << "models/saycan-lm.gguf is not there yet";
  Planner planner({model, 1}, shipped_affordance(kitchen_skills()), kitchen_skills());
  sim::Kitchen kitchen(shipped_robot(), shipped_scene());
  const auto result = planner.run("bring me a snack", kitchen);
  EXPECT_EQ(result.end, RunEnd::done) << result.message;
  bool snack_at_user = false;
  for (const auto& o : shipped_scene().objects())
    snack_at_user = snack_at_user || (o.category == "snack" && result.final_state.objects.at(o.name) == "user");
  EXPECT_TRUE(snack_at_user) << to_json(result).dump(1);
}

TEST(Planner, TheShippedModelEndsNonsenseWithinSixSteps) {
  const auto* model = test::shipped_language_model();
  if (model == nullptr) GTEST_SKIP() << "the shipped language model is not there yet";
  Planner planner(std::span(model, 1), shipped_affordance(kitchen_skills()), kitchen_skills());
  for (const char* nonsense :
       {"purple monkey dishwasher", "colourless green ideas sleep furiously", "zxqv blorp fnord"}) {
    SCOPED_TRACE(nonsense);
    sim::Kitchen kitchen(shipped_robot(), shipped_scene());
    const auto initial = kitchen.symbolic();
    std::vector<ObservedStep> observed;
    const auto result = planner.run(nonsense, kitchen, [&](const StepRecord& step) {
      observed.push_back(
          {observed.empty() ? initial : observed.back().after, step.chosen, step.ok, kitchen.symbolic()});
    });
    // The shipped model reads some nonsense as an errand with one object (find, pick up, go
    // somewhere, put down, done, the drawer opened first where it puts the object away): six
    // steps, the most a run here may take.
    EXPECT_LE(result.steps.size(), 6u) << to_json(result).dump(1);
    EXPECT_TRUE(result.end == RunEnd::done || result.end == RunEnd::infeasible)
        << end_name(result.end) << ": " << result.message;
    EXPECT_FALSE(retries_a_twice_failed_skill(observed));
    for (std::size_t k = 0; k < observed.size(); ++k) {
      for (std::size_t j = 0; j < k; ++j) {
        const auto& failed = observed[j];
        EXPECT_FALSE(!failed.ok && failed.after == failed.before && observed[k].before == failed.before &&
                     observed[k].skill == failed.skill)
            << "step " << k + 1 << " tried " << failed.skill << " again from the state it failed from at step "
            << j + 1;
      }
    }
  }
}

}  // namespace
}  // namespace saycan::planner
