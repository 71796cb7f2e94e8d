#include "planner/benchmark_run.hpp"

namespace saycan::planner {

bool ideal_effects_reach(const std::vector<StepRecord>& steps, sim::SymbolicState initial, const skills::SkillRegistry& registry,
                         const SuccessPredicate& goal) {
  for (const auto& step : steps) registry.at(step.chosen).apply_ideal(initial);
  return goal.holds(initial);
}

BenchmarkOutcome run_benchmark_instruction(Planner& planner, const skills::SkillRegistry& registry, const sim::Robot& robot,
                                           const sim::Scene& scene, const BenchmarkInstruction& instruction, std::uint64_t seed,
                                           const std::function<void(const StepRecord&)>& on_step) {
  sim::Kitchen kitchen(robot, scene, seed);
  set_up(kitchen, instruction);
  kitchen.noise.enabled = true;
  const sim::SymbolicState initial = kitchen.symbolic();
  BenchmarkOutcome out;
  out.run = planner.run(instruction.instruction, kitchen, on_step);
  out.plan_success = out.run.end == RunEnd::done && ideal_effects_reach(out.run.steps, initial, registry, instruction.success);
  out.exec_success = instruction.success.holds(out.run.final_state);
  return out;
}

}  // namespace saycan::planner
