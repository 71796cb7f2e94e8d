#include "affordance/rollout_collector.hpp"

#include "skills/skill_sampler.hpp"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace saycan::affordance {

CollectReport collect_rollouts(const sim::Robot& robot, const sim::Scene& scene, const skills::SkillRegistry& registry,
                               const FeatureLayout& layout, const CollectOptions& options,
                               const std::function<void(const RolloutSample&)>& sink,
                               const std::function<void(long long done)>& progress) {
  const auto began = std::chrono::steady_clock::now();
  std::map<const skills::Skill*, int> ids;
  for (std::size_t i = 0; i < registry.entries().size(); ++i) ids[registry.entries()[i].skill.get()] = static_cast<int>(i);
  const auto allowed = [&](const skills::Skill& s) {
    return !s.goal().object || options.excluded_objects.count(s.goal().object->name) == 0;
  };
  const int per_state = std::max(1, options.skills_per_state);
  const long long states = (options.rollouts + per_state - 1) / per_state;

  std::atomic<long long> next_state{0};
  std::atomic<long long> done{0}, successes{0};
  std::mutex out;
  auto worker = [&] {
    for (long long k = next_state++; k < states; k = next_state++) {
      // The kitchen and every draw from it depend on the seed and k alone.
      sim::Kitchen base(robot, scene, options.seed * 1000003ULL + static_cast<std::uint64_t>(k));
      base.randomize();
      base.noise.enabled = options.noise;
      const auto symbolic = base.symbolic();
      for (int j = 0; j < per_state && k * per_state + j < options.rollouts; ++j) {
        sim::Kitchen kitchen = base;
        const auto& skill = skills::sample_skill(registry, symbolic, kitchen.rng(), 0.8, allowed);
        RolloutSample sample;
        sample.state = layout.state(kitchen, FeatureLayout::object_of(skill.goal()));
        sample.goal = layout.goal(skill.goal());
        const auto outcome = skill.execute(kitchen);
        sample.success = outcome.ok;
        sample.duration = outcome.duration;
        sample.goal_id = ids.at(&skill);
        sample.state_id = k;
        successes += outcome.ok ? 1 : 0;
        const long long finished = ++done;
        std::lock_guard lock(out);
        sink(sample);
        if (finished % 50 == 0) progress(finished);
        // Different skills from one state: each copy draws from its own stream.
        base.rng().discard(1);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, options.threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return {done.load(), successes.load(), std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count()};
}

}  // namespace saycan::affordance
