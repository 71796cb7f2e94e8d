#include "bench/decision_benchmark.hpp"

#include "bench/statistics.hpp"
#include "planner/benchmark_run.hpp"
#include "skills/composite_skill.hpp"
#include "skills/skill_family.hpp"

#include <memory>
#include <stdexcept>
#include <string>

namespace saycan::bench {
namespace {

// The registry's skill of `family` acting on `object` or at `location`.
std::shared_ptr<const skills::Skill> built_in(const skills::SkillRegistry& registry, const char* family,
                                              const std::string& object, const std::string& location) {
  for (const auto& entry : registry.entries()) {
    const skills::GoalDescriptor& goal = entry.skill->goal();
    if (goal.family != family) continue;
    if (!object.empty() && (!goal.object || goal.object->name != object)) continue;
    if (!location.empty() && (!goal.location || goal.location->name != location)) continue;
    return entry.skill;
  }
  throw std::invalid_argument("the skills have no '" + std::string(family) + "' skill for " +
                              (object.empty() ? location : object));
}

std::string filled(std::string text, const std::string& object, const std::string& location) {
  text.replace(text.find("{o}"), 3, object);
  text.replace(text.find("{l}"), 3, location);
  return text;
}

DecisionTimes time_decisions(std::span<const lm::LanguageModel> models, const affordance::AffordanceScorer& affordance,
                             const skills::SkillRegistry& registry, const sim::Robot& robot, const sim::Scene& scene,
                             std::span<const planner::BenchmarkInstruction> instructions,
                             const planner::PlannerOptions& options, const std::function<void()>& on_run) {
  planner::Planner planner(models, affordance, registry, options);
  DecisionTimes times;
  times.skills = registry.size();
  for (const auto& instruction : instructions) {
    const auto outcome = planner::run_benchmark_instruction(planner, registry, robot, scene, instruction, 1);
    for (const auto& step : outcome.run.steps) times.ms.push_back(step.decision_ms);
    if (on_run) on_run();
  }
  if (times.ms.empty()) throw std::invalid_argument("no instruction to time the planner's decisions on");
  times.median_ms = median(times.ms);
  times.p90_ms = percentile(times.ms, 0.9);
  return times;
}

}  // namespace

std::size_t add_composite_skills(skills::SkillRegistry& registry, const sim::Scene& scene, std::size_t total) {
  const std::size_t possible =
      registry.size() + std::size(kCompositeTemplates) * scene.objects().size() * scene.locations().size();
  if (total > possible) {
    throw std::invalid_argument("the scene's " + std::to_string(scene.objects().size()) + " objects and " +
                                std::to_string(scene.locations().size()) + " locations make at most " +
                                std::to_string(possible) + " skills, not " + std::to_string(total));
  }
  std::size_t added = 0;
  for (const char* form : kCompositeTemplates) {
    for (const auto& object : scene.objects()) {
      for (const auto& location : scene.locations()) {
        if (registry.size() >= total) return added;
        std::vector<std::shared_ptr<const skills::Skill>> steps = {
            built_in(registry, skills::family::kFind, object.name, ""),
            built_in(registry, skills::family::kPick, object.name, ""),
            built_in(registry, skills::family::kGoTo, "", location.name),
            built_in(registry, skills::family::kPutDown, object.name, "")};
        registry.add(
            std::make_shared<skills::CompositeSkill>(filled(form, object.name, location.name), std::move(steps)),
            "generated");
        ++added;
      }
    }
  }
  return added;
}

DecisionBenchmarkResult run_decision_benchmark(
    std::span<const lm::LanguageModel> models,
    const std::function<affordance::AffordanceScorer(const skills::SkillRegistry&)>& affordance_for,
    const skills::SkillRegistry& registry, const sim::Robot& robot, const sim::Scene& scene,
    std::span<const planner::BenchmarkInstruction> instructions, const DecisionBenchmarkOptions& options,
    const std::function<void(std::size_t done)>& on_run) {
  skills::SkillRegistry extended = registry;
  add_composite_skills(extended, scene, options.skills);
  std::size_t done = 0;
  const auto ran = [&] {
    if (on_run) on_run(++done);
  };
  DecisionBenchmarkResult result;
  result.base =
      time_decisions(models, affordance_for(registry), registry, robot, scene, instructions, options.planner, ran);
  result.extended =
      time_decisions(models, affordance_for(extended), extended, robot, scene, instructions, options.planner, ran);
  result.ratio = result.extended.median_ms / result.base.median_ms;
  return result;
}

}  // namespace saycan::bench
