// Micro-benchmarks of affordance inference: what the planner pays per step to score every
// skill at the current state (the state stream once, then one matrix-vector product against
// the cached goal embeddings), and its parts. Shapes are the defaults of UvfaShape with a
// state and goal size like the kitchen's features.
#include "affordance/uvfa_model.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace saycan::affordance;

constexpr int kStateDim = 256;
constexpr int kGoalDim = 48;
constexpr int kSkills = 53;

struct Fixture {
  UvfaModel model{UvfaShape{kStateDim, kGoalDim}, 7};
  Eigen::VectorXf state = Eigen::VectorXf::Random(kStateDim);
  Eigen::MatrixXf goal_embeddings = model.embed_goals(Eigen::MatrixXf::Random(kSkills, kGoalDim));
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_ScoreAllSkills(benchmark::State& state) {
  auto& f = fixture();
  Eigen::VectorXf phi, values;
  for (auto _ : state) {
    f.model.embed_state(f.state.data(), phi);
    f.model.values(phi, f.goal_embeddings, values);
    benchmark::DoNotOptimize(values.data());
  }
}
BENCHMARK(BM_ScoreAllSkills)->Unit(benchmark::kMicrosecond);

void BM_EmbedState(benchmark::State& state) {
  auto& f = fixture();
  Eigen::VectorXf phi;
  for (auto _ : state) {
    f.model.embed_state(f.state.data(), phi);
    benchmark::DoNotOptimize(phi.data());
  }
}
BENCHMARK(BM_EmbedState)->Unit(benchmark::kMicrosecond);

void BM_ValuesFromCachedEmbeddings(benchmark::State& state) {
  auto& f = fixture();
  const Eigen::VectorXf phi = f.model.embed_state(f.state.data());
  Eigen::VectorXf values;
  for (auto _ : state) {
    f.model.values(phi, f.goal_embeddings, values);
    benchmark::DoNotOptimize(values.data());
  }
}
BENCHMARK(BM_ValuesFromCachedEmbeddings)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
