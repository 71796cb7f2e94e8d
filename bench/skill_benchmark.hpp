// The skill benchmark behind `saycan bench skills`: rollouts of the real skills from random
// kitchens with the noise model on, timed per family, on as many threads as asked.
#pragma once

#include "skills/skill_registry.hpp"

#include <functional>
#include <map>
#include <string>

namespace saycan::bench {

struct SkillBenchmarkOptions {
  int rollouts = 400;
  std::uint64_t seed = 1;
  int threads = 2;
  bool noise = true;
};

struct FamilyFigures {
  int rollouts = 0;
  int succeeded = 0;
  double median_ms = 0.0;               // wall time of one execution
  double success_median_ms = 0.0;       // of those that succeeded: the whole skill, done
  std::map<std::string, int> failures;  // how often each reason was given
};

struct SkillBenchmarkResult {
  std::map<std::string, FamilyFigures> families;
  double rollouts_per_second = 0.0;  // over all threads, random state drawing included
  double wall_seconds = 0.0;
};

SkillBenchmarkResult run_skill_benchmark(const sim::Robot& robot, const sim::Scene& scene,
                                         const skills::SkillRegistry& registry, const SkillBenchmarkOptions& options,
                                         const std::function<void(int done)>& progress);

}  // namespace saycan::bench
