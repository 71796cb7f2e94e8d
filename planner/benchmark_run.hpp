// One benchmark instruction run by the planner as docs/architecture.md defines its success: in a
// kitchen set up as the instruction says, with the noise model on, and then judged twice.
// Plan success: the chosen skills, applied with their ideal effects to the initial state,
// satisfy the predicate, and the planner chose "done". Execution success: the state the real
// run ended in satisfies it.
#pragma once

#include "planner/benchmark_file.hpp"
#include "planner/planner.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::planner {

struct BenchmarkOutcome {
  RunResult run;
  bool plan_success = false;
  bool exec_success = false;
  bool retried_twice_failed = false;  // see retries_a_twice_failed_skill, over the states the kitchen went through
};

// A step as the kitchen saw it: the state it was chosen in, and the state it left.
struct ObservedStep {
  sim::SymbolicState before;
  std::string skill;
  bool ok = false;
  sim::SymbolicState after;
};

// Whether a skill was chosen again from a state it had already failed from twice, both
// failures leaving that state as it was: what the planner's failure memory rules out.
bool retries_a_twice_failed_skill(const std::vector<ObservedStep>& steps);

// Over benchmark runs: how many retried a twice failed skill (should be none), and how many
// ended right after a failed step (failed_step_before_end).
struct FailureTally {
  int retried_twice_failed = 0;
  int ended_after_failure = 0;
  void add(const BenchmarkOutcome& outcome);
  // {"retried_twice_failed_runs", "ended_after_failure_runs"}
  nlohmann::json json() const;
  // "runs that retried a skill failed twice from the same state: 0; ended right after a failed step: 7"
  std::string text() const;
};

// Whether `steps`' skills, applied with ideal effects from `initial` (an impossible one
// changes nothing and is not done), end where `goal` holds.
bool ideal_effects_reach(const std::vector<StepRecord>& steps, sim::SymbolicState initial,
                         const skills::SkillRegistry& registry, const SuccessPredicate& goal);

// The kitchen seed of run `seed` of the instruction `instruction_id`. With the run number
// alone as the seed, every instruction drew the same noise in run k (in one of five runs the
// first grasp of nearly every instruction slipped three times), so K runs were one draw shared
// by all instructions, not K each. Mixing in the id keeps `--only` repeating a run exactly.
std::uint64_t run_seed(std::string_view instruction_id, std::uint64_t seed);

// Run `seed` of `instruction`: the kitchen's noise and the free spots its objects are set at
// come from run_seed; on_step is the planner's, called after every step. The kitchen's state
// before and after every step judges retried_twice_failed.
BenchmarkOutcome run_benchmark_instruction(Planner& planner, const skills::SkillRegistry& registry,
                                           const sim::Robot& robot, const sim::Scene& scene,
                                           const BenchmarkInstruction& instruction, std::uint64_t seed,
                                           const std::function<void(const StepRecord&)>& on_step = {});

}  // namespace saycan::planner
