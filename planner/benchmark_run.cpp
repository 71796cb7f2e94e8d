#include "planner/benchmark_run.hpp"

#include "planner/failure_memory.hpp"

#include <array>
#include <random>
#include <set>
#include <vector>

namespace saycan::planner {

std::uint64_t run_seed(std::string_view instruction_id, std::uint64_t seed) {
  // std::seed_seq's mixing is specified by the standard, so the figures are the same everywhere.
  std::vector<std::uint32_t> words;
  for (const char c : instruction_id) words.push_back(static_cast<unsigned char>(c));
  words.push_back(static_cast<std::uint32_t>(seed));
  words.push_back(static_cast<std::uint32_t>(seed >> 32));
  std::seed_seq mixed(words.begin(), words.end());
  std::array<std::uint32_t, 2> out{};
  mixed.generate(out.begin(), out.end());
  return (static_cast<std::uint64_t>(out[0]) << 32) | out[1];
}

bool ideal_effects_reach(const std::vector<StepRecord>& steps, sim::SymbolicState initial,
                         const skills::SkillRegistry& registry, const SuccessPredicate& goal) {
  std::set<std::string> did;
  for (const auto& step : steps) {
    if (registry.at(step.chosen).apply_ideal(initial)) did.insert(step.chosen);
  }
  return goal.holds(initial, did);
}

BenchmarkOutcome run_benchmark_instruction(Planner& planner, const skills::SkillRegistry& registry,
                                           const sim::Robot& robot, const sim::Scene& scene,
                                           const BenchmarkInstruction& instruction, std::uint64_t seed,
                                           const std::function<void(const StepRecord&)>& on_step) {
  sim::Kitchen kitchen(robot, scene, run_seed(instruction.id, seed));
  set_up(kitchen, instruction);
  kitchen.noise.enabled = true;
  const sim::SymbolicState initial = kitchen.symbolic();
  BenchmarkOutcome out;
  std::vector<ObservedStep> observed;
  out.run = planner.run(instruction.instruction, kitchen, [&](const StepRecord& step) {
    observed.push_back({observed.empty() ? initial : observed.back().after, step.chosen, step.ok, kitchen.symbolic()});
    if (on_step) on_step(step);
  });
  out.plan_success =
      out.run.end == RunEnd::done && ideal_effects_reach(out.run.steps, initial, registry, instruction.success);
  std::set<std::string> did;
  for (const auto& step : out.run.steps) {
    if (step.ok) did.insert(step.chosen);
  }
  out.exec_success = instruction.success.holds(out.run.final_state, did);
  out.retried_twice_failed = retries_a_twice_failed_skill(observed);
  return out;
}

bool retries_a_twice_failed_skill(const std::vector<ObservedStep>& steps) {
  FailureMemory failed;
  for (const auto& step : steps) {
    if (failed.failures(step.before, step.skill) >= kFailuresToRuleOut) return true;
    if (step.ok) {
      failed.forget();
    } else if (step.after == step.before) {
      failed.record(step.before, step.skill);
    }
  }
  return false;
}

void FailureTally::add(const BenchmarkOutcome& outcome) {
  retried_twice_failed += outcome.retried_twice_failed;
  ended_after_failure += failed_step_before_end(outcome.run) != nullptr;
}

nlohmann::json FailureTally::json() const {
  return {{"retried_twice_failed_runs", retried_twice_failed}, {"ended_after_failure_runs", ended_after_failure}};
}

std::string FailureTally::text() const {
  return "runs that retried a skill failed twice from the same state: " + std::to_string(retried_twice_failed) +
         "; ended right after a failed step: " + std::to_string(ended_after_failure);
}

}  // namespace saycan::planner
