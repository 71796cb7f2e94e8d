// Rollouts for the value function: random kitchens (the seeded randomisation of the skill
// library), from each a few skills attempted by their real executors with the noise model
// on, each recorded with the state and goal features and whether it worked.
#pragma once

#include "affordance/features.hpp"
#include "skills/skill_registry.hpp"

#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace saycan::affordance {

struct RolloutSample {
  std::vector<float> state;
  std::vector<float> goal;
  bool success = false;
  double duration = 0.0;      // simulated seconds
  int goal_id = 0;            // the skill's index in the registry
  std::int64_t state_id = 0;  // the random kitchen it started from
};

struct CollectOptions {
  long long rollouts = 1000;
  std::uint64_t seed = 1;
  int threads = 2;
  bool noise = true;
  int skills_per_state = 4;  // each tried on its own copy of the kitchen
  // The share of attempts drawn among the skills whose ideal effect is possible; the others are
  // drawn among all, so that the model also learns what cannot work.
  double possible_share = 0.8;
  std::set<std::string> excluded_objects;  // skills on these objects are never tried
  // Rollouts of this one skill only (learning a plugged-in skill), from kitchens where its
  // ideal effect is possible this share of the time, found by drawing kitchens until one is.
  const skills::Skill* only = nullptr;
  double feasible_share = 0.5;
};

struct CollectReport {
  long long rollouts = 0;
  long long successes = 0;
  double seconds = 0.0;
};

// `sink` is called from the worker threads, one sample at a time, under a lock: it may write
// to a file directly. `progress` likewise, every few rollouts.
CollectReport collect_rollouts(const sim::Robot& robot, const sim::Scene& scene, const skills::SkillRegistry& registry,
                               const FeatureLayout& layout, const CollectOptions& options,
                               const std::function<void(const RolloutSample&)>& sink,
                               const std::function<void(long long done)>& progress);

}  // namespace saycan::affordance
