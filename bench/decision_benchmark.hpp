// The planner's decision time as the number of skills grows, as SayCan scored 551 skills at
// every step: the skills of the given registry, then the same registry with composite skills
// added ("bring the apple to the table": find, pick up, go to, put down), made from the
// scene's objects and locations until there are as many skills as asked. Both run the same
// instructions in one process, so that the ratio of their medians is measured under the same
// load.
#pragma once

#include "affordance/affordance_scorer.hpp"
#include "lm/language_model.hpp"
#include "planner/benchmark_file.hpp"
#include "planner/planner.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "skills/skill_registry.hpp"

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace saycan::bench {

// The composite skills' texts and steps come from these templates, each filled with every
// object and location of the scene: for 15 objects and 5 locations, 75 skills a template.
inline constexpr const char* kCompositeTemplates[] = {
    "bring the {o} to the {l}",   "move the {o} to the {l}",     "take the {o} over to the {l}",
    "carry the {o} to the {l}",   "put the {o} by the {l}",      "leave the {o} at the {l}",
    "deliver the {o} to the {l}", "drop the {o} off at the {l}", "set the {o} at the {l}",
    "get the {o} to the {l}",
};

// Adds composite skills to `registry` until it holds `total`, and returns how many it added.
// Throws std::invalid_argument when the scene's objects and locations make fewer than that
// (the message says how many they can make), or when the registry lacks a built-in step.
std::size_t add_composite_skills(skills::SkillRegistry& registry, const sim::Scene& scene, std::size_t total);

struct DecisionTimes {
  std::size_t skills = 0;
  std::vector<double> ms;  // every step's decision time, in the order they ran
  double median_ms = 0.0;
  double p90_ms = 0.0;
};

struct DecisionBenchmarkResult {
  DecisionTimes base;      // the registry given
  DecisionTimes extended;  // with the composite skills added
  double ratio = 0.0;      // extended median / base median
};

struct DecisionBenchmarkOptions {
  std::size_t skills = 551;  // in all, in the extended registry
  planner::PlannerOptions planner;
};

// Runs each instruction once (run 1 of the benchmark's seeds) with the base registry, then with
// the extended one. `affordance_for` makes the value function over a registry. on_run is called
// after each run with how many of the 2 × instructions are done.
DecisionBenchmarkResult run_decision_benchmark(
    std::span<const lm::LanguageModel> models,
    const std::function<affordance::AffordanceScorer(const skills::SkillRegistry&)>& affordance_for,
    const skills::SkillRegistry& registry, const sim::Robot& robot, const sim::Scene& scene,
    std::span<const planner::BenchmarkInstruction> instructions, const DecisionBenchmarkOptions& options,
    const std::function<void(std::size_t done)>& on_run = {});

}  // namespace saycan::bench
