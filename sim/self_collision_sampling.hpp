// The sampling of a self-collision matrix as loads and `saycan robot-setup` run it: the same
// samples and seed for both, so that a matrix set up once is the one a load would sample, and a
// way to hear how far it has got, since with meshes it takes seconds to minutes.
#pragma once

#include "sim/robot_model.hpp"
#include "sim/self_collision_matrix.hpp"

#include <cstdint>
#include <functional>

namespace saycan::sim {

// SelfCollisionMatrix::compute()'s defaults.
inline constexpr int kSelfCollisionSamples = 10000;
inline constexpr std::uint64_t kSelfCollisionSeed = 1;

// Told the number of states sampled so far, every hundred and at the end.
using SamplingProgress = std::function<void(int sampled)>;

// SelfCollisionMatrix::compute, telling `progress` (when given) how far it has got.
SelfCollisionMatrix sample_self_collision_matrix(const RobotModel& model, int samples, std::uint64_t seed,
                                                 const SamplingProgress& progress);

}  // namespace saycan::sim
