#include "bench/skill_benchmark.hpp"

#include "bench/statistics.hpp"
#include "skills/skill_sampler.hpp"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

namespace saycan::bench {

SkillBenchmarkResult run_skill_benchmark(const sim::Robot& robot, const sim::Scene& scene,
                                         const skills::SkillRegistry& registry, const SkillBenchmarkOptions& options,
                                         const std::function<void(int done)>& progress) {
  using Clock = std::chrono::steady_clock;
  struct Sample {
    std::string family;
    bool ok;
    double ms;
    std::string reason;
  };
  std::vector<Sample> samples(static_cast<std::size_t>(options.rollouts));
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  const auto began = Clock::now();
  // Rollout k draws its kitchen and its skill from seed + k alone, so the figures do not
  // depend on how rollouts fall onto threads.
  auto worker = [&] {
    for (int k = next++; k < options.rollouts; k = next++) {
      const std::uint64_t seed = options.seed * 1000003ULL + static_cast<std::uint64_t>(k);
      sim::Kitchen kitchen(robot, scene, seed);
      kitchen.randomize();
      kitchen.noise.enabled = options.noise;
      const auto& skill = skills::sample_skill(registry, kitchen.symbolic(), kitchen.rng());
      const auto t0 = Clock::now();
      const auto outcome = skill.execute(kitchen);
      samples[static_cast<std::size_t>(k)] = {skill.family(), outcome.ok,
                                              std::chrono::duration<double, std::milli>(Clock::now() - t0).count(),
                                              outcome.reason};
      const int finished = ++done;
      if (finished % 25 == 0) {
        std::lock_guard lock(progress_mutex);
        progress(finished);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, options.threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  SkillBenchmarkResult result;
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - began).count();
  result.rollouts_per_second = options.rollouts / result.wall_seconds;
  std::map<std::string, std::vector<double>> times, success_times;
  for (const auto& s : samples) {
    auto& f = result.families[s.family];
    ++f.rollouts;
    f.succeeded += s.ok ? 1 : 0;
    times[s.family].push_back(s.ms);
    if (s.ok) success_times[s.family].push_back(s.ms);
    else ++f.failures[s.reason];
  }
  for (auto& [family, f] : result.families) {
    f.median_ms = median(times[family]);
    f.success_median_ms = median(success_times[family]);
  }
  return result;
}

}  // namespace saycan::bench
