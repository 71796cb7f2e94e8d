#include "affordance/rollout_collector.hpp"

#include "skills/skill_sampler.hpp"

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

namespace saycan::affordance {
namespace {
constexpr std::uint64_t kFeasibleDraws = 2000;  // kitchens drawn at most to find one that suits
}

CollectReport collect_rollouts(const sim::Robot& robot, const sim::Scene& scene, const skills::SkillRegistry& registry,
                               const FeatureLayout& layout, const CollectOptions& options,
                               const std::function<void(const RolloutSample&)>& sink,
                               const std::function<void(long long done)>& progress) {
  const auto began = std::chrono::steady_clock::now();
  std::map<const skills::Skill*, int> ids;
  for (std::size_t i = 0; i < registry.entries().size(); ++i)
    ids[registry.entries()[i].skill.get()] = static_cast<int>(i);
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
      const std::uint64_t seed = options.seed * 1000003ULL + static_cast<std::uint64_t>(k);
      auto drawn = std::make_unique<sim::Kitchen>(robot, scene, seed);
      drawn->randomize();
      if (options.only != nullptr &&
          std::uniform_real_distribution<double>(0, 1)(drawn->rng()) < options.feasible_share) {
        for (std::uint64_t attempt = 1; attempt <= kFeasibleDraws; ++attempt) {
          auto probe = drawn->symbolic();
          if (options.only->apply_ideal(probe)) break;
          drawn = std::make_unique<sim::Kitchen>(robot, scene, seed + attempt * 0x9E3779B97F4A7C15ULL);
          drawn->randomize();
        }
      }
      sim::Kitchen& base = *drawn;
      base.noise.enabled = options.noise;
      const auto symbolic = base.symbolic();
      for (int j = 0; j < per_state && k * per_state + j < options.rollouts; ++j) {
        sim::Kitchen kitchen = base;
        const auto& skill = options.only != nullptr ? *options.only
                                                    : skills::sample_skill(registry, symbolic, kitchen.rng(),
                                                                           options.possible_share, allowed);
        RolloutSample sample;
        sample.state = layout.state(kitchen, FeatureLayout::object_of(skill.goal()));
        sample.goal = layout.goal(skill.goal());
        const auto outcome = skill.execute(kitchen);
        sample.success = outcome.ok;
        sample.duration = outcome.duration;
        sample.goal_id = ids.count(&skill) ? ids.at(&skill) : -1;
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
  return {done.load(), successes.load(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count()};
}

}  // namespace saycan::affordance
