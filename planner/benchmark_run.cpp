#include "planner/benchmark_run.hpp"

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

bool ideal_effects_reach(const std::vector<StepRecord>& steps, sim::SymbolicState initial, const skills::SkillRegistry& registry,
                         const SuccessPredicate& goal) {
  std::set<std::string> did;
  for (const auto& step : steps) {
    if (registry.at(step.chosen).apply_ideal(initial)) did.insert(step.chosen);
  }
  return goal.holds(initial, did);
}

BenchmarkOutcome run_benchmark_instruction(Planner& planner, const skills::SkillRegistry& registry, const sim::Robot& robot,
                                           const sim::Scene& scene, const BenchmarkInstruction& instruction, std::uint64_t seed,
                                           const std::function<void(const StepRecord&)>& on_step) {
  sim::Kitchen kitchen(robot, scene, run_seed(instruction.id, seed));
  set_up(kitchen, instruction);
  kitchen.noise.enabled = true;
  const sim::SymbolicState initial = kitchen.symbolic();
  BenchmarkOutcome out;
  out.run = planner.run(instruction.instruction, kitchen, on_step);
  out.plan_success = out.run.end == RunEnd::done && ideal_effects_reach(out.run.steps, initial, registry, instruction.success);
  std::set<std::string> did;
  for (const auto& step : out.run.steps) {
    if (step.ok) did.insert(step.chosen);
  }
  out.exec_success = instruction.success.holds(out.run.final_state, did);
  return out;
}

}  // namespace saycan::planner
