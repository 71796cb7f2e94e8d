// Which pairs of a robot's links are checked against each other. Like MoveIt's setup
// assistant, pairs are disabled when they are adjacent, collide in (nearly) every sampled
// state, or never collide in any (nor come within 2 cm, so that a contact rare enough for
// the samples to miss is still checked): computed once per robot and shared by all its worlds.
#pragma once

#include "sim/robot_model.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace saycan::sim {

class SelfCollisionMatrix {
 public:
  enum class Reason { Enabled, Adjacent, Always, Never };
  struct Pair {
    int first = -1;
    int second = -1;
    Reason reason = Reason::Enabled;
  };

  // Raise it with every change to compute() that can change its answer: cached matrices
  // (self_collision_cache.hpp) are keyed by it.
  static constexpr int kAlgorithmVersion = 2;

  static SelfCollisionMatrix compute(const RobotModel& model, int samples = 10000, std::uint64_t seed = 1);
  // A matrix read back from a file (self_collision_cache.hpp); throws SimError when a pair
  // names a link outside [0, link_count) or a link with itself.
  static SelfCollisionMatrix from_pairs(int link_count, std::vector<Pair> pairs);

  int link_count() const { return static_cast<int>(enabled_.size()); }

  const std::vector<Pair>& pairs() const { return pairs_; }  // every pair of links with geometry
  bool enabled(int first, int second) const;
  int enabled_count() const;

 private:
  std::vector<Pair> pairs_;
  std::vector<std::vector<char>> enabled_;  // [link][link]
};

const char* to_string(SelfCollisionMatrix::Reason reason);

}  // namespace saycan::sim
