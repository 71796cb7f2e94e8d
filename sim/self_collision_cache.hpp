// The self-collision matrix, sampled once per robot and kept in the cache folder: with mesh
// geometry the sampling takes seconds, and every start of every command would pay it again.
// A file is named by a digest of all the matrix depends on (the URDF's bytes, every mesh
// file's bytes, the profile's bytes, the sampling parameters and the version of the sampling
// code), so an edited robot misses the cache rather than reading a stale matrix. A file that
// does not check out whole (cut short, flipped bytes, another robot's) is ignored and
// replaced; a cache that cannot be read or written only costs the sampling time.
#pragma once

#include "sim/robot_model.hpp"
#include "sim/self_collision_matrix.hpp"

#include <filesystem>

namespace saycan::sim {

// `model` must have been read from `urdf`; `profile` may be empty (a profile made in code).
// An empty `dir` computes without a cache. Throws only what computing the matrix throws.
SelfCollisionMatrix cached_self_collision_matrix(const RobotModel& model, const std::filesystem::path& urdf,
                                                 const std::filesystem::path& profile,
                                                 const std::filesystem::path& dir);

}  // namespace saycan::sim
