// Micro-benchmarks (Google Benchmark) of the motion stack's inner loops: forward kinematics,
// the Jacobian, a full-state validity check, IK, and one arm plan. `saycan bench motion` gives
// the figures the README quotes; these isolate where the time goes.
#include "sim/arm_planner.hpp"
#include "sim/grasp_pose.hpp"
#include "sim/ik_solver.hpp"
#include "sim/simulated_robot.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace saycan::sim;

struct Kitchen {
  Robot robot = Robot::load(models_dir() / "robot" / "saycan_robot.json");
  Scene scene = Scene::load(models_dir() / "scenes" / "kitchen.json");
  SimulatedRobot sim{robot, scene};
};

Kitchen& kitchen() {
  static Kitchen k;
  return k;
}

std::vector<Eigen::VectorXd> random_arm_configurations(int n) {
  IkSolver sampler(*kitchen().robot.arm);
  std::mt19937_64 rng(1);
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < n; ++i) out.push_back(sampler.random_configuration(rng));
  return out;
}

void BM_ForwardKinematicsAllLinks(benchmark::State& state) {
  auto& k = kitchen();
  const auto qs = random_arm_configurations(256);
  RobotState s = k.sim.state();
  std::vector<Eigen::Isometry3d> poses;
  std::size_t i = 0;
  for (auto _ : state) {
    k.robot.arm->insert(qs[i++ % qs.size()], s.q);
    k.robot.model->link_transforms(s.q, poses);
    benchmark::DoNotOptimize(poses.data());
  }
}
BENCHMARK(BM_ForwardKinematicsAllLinks);

void BM_TipPoseAndJacobian(benchmark::State& state) {
  const auto& arm = *kitchen().robot.arm;
  const auto qs = random_arm_configurations(256);
  Eigen::Isometry3d pose;
  Jacobian J(6, arm.dof());
  std::size_t i = 0;
  for (auto _ : state) {
    arm.tip_pose_and_jacobian(qs[i++ % qs.size()], pose, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_TipPoseAndJacobian);

void BM_FullStateValidityCheck(benchmark::State& state) {
  auto& k = kitchen();
  const auto qs = random_arm_configurations(1024);
  RobotState s = k.sim.state();
  std::size_t i = 0;
  for (auto _ : state) {
    k.robot.arm->insert(qs[i++ % qs.size()], s.q);
    benchmark::DoNotOptimize(k.sim.world().in_collision(s));
  }
}
BENCHMARK(BM_FullStateValidityCheck);

void BM_InverseKinematics(benchmark::State& state) {
  const auto& arm = *kitchen().robot.arm;
  IkSolver ik(arm);
  const auto qs = random_arm_configurations(256);
  const Eigen::VectorXd seed = arm.extract(kitchen().sim.state().q);
  std::mt19937_64 rng(2);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.solve(arm.tip_pose(qs[i++ % qs.size()]), seed, rng));
  }
}
BENCHMARK(BM_InverseKinematics);

void BM_ArmPlanToPregrasp(benchmark::State& state) {
  auto& k = kitchen();
  const auto& can = k.scene.object("coke can");
  RobotState start = k.sim.state();
  start.base = k.scene.approach_pose(k.scene.location(can.place), can.pose.translation().head<2>());
  const auto target =
      top_down_pose(can.pose.translation() + Eigen::Vector3d(0, 0, 0.5 * can.height() + 0.1), start.base.theta);
  ArmPlanner planner(k.sim.world(), *k.robot.arm);
  MotionOptions options;
  for (auto _ : state) {
    ++options.seed;
    benchmark::DoNotOptimize(planner.plan_to_pose(start, target, options));
  }
}
BENCHMARK(BM_ArmPlanToPregrasp)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
