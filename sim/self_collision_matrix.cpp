#include "sim/self_collision_matrix.hpp"

#include "sim/self_collision_sampling.hpp"

#include "sim/error.hpp"
#include "sim/robot_bodies.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <random>
#include <string>

namespace saycan::sim {
namespace {

// A pair counts as "never" only when no sample brings it within this distance (m).
constexpr double kNeverMargin = 0.02;

// Links joined by a joint are adjacent, and so are links joined through links that have no
// geometry (a tool frame, a mount), because nothing between them could keep them apart: that
// includes two children of one bare mount, so the walk goes both up and down the tree.
bool adjacent(const RobotModel& model, int a, int b) {
  std::vector<char> seen(model.links().size(), 0);
  std::vector<int> stack{a};
  seen[a] = 1;
  while (!stack.empty()) {
    const Link& link = model.links()[stack.back()];
    stack.pop_back();
    std::vector<int> neighbours;
    if (link.parent_joint >= 0) neighbours.push_back(model.joints()[link.parent_joint].parent_link);
    for (int j : link.child_joints) neighbours.push_back(model.joints()[j].child_link);
    for (int l : neighbours) {
      if (l == b) return true;
      if (seen[l]) continue;
      seen[l] = 1;
      if (model.links()[l].collisions.empty()) stack.push_back(l);
    }
  }
  return false;
}

}  // namespace

const char* to_string(SelfCollisionMatrix::Reason reason) {
  switch (reason) {
    case SelfCollisionMatrix::Reason::Enabled: return "enabled";
    case SelfCollisionMatrix::Reason::Adjacent: return "adjacent";
    case SelfCollisionMatrix::Reason::Always: return "always";
    case SelfCollisionMatrix::Reason::Never: return "never";
  }
  return "?";
}

SelfCollisionMatrix SelfCollisionMatrix::compute(const RobotModel& model, int samples, std::uint64_t seed) {
  return sample_self_collision_matrix(model, samples, seed, {});
}

SelfCollisionMatrix sample_self_collision_matrix(const RobotModel& model, int samples, std::uint64_t seed,
                                                 const SamplingProgress& progress) {
  using Reason = SelfCollisionMatrix::Reason;
  std::vector<SelfCollisionMatrix::Pair> pairs;
  const int n = static_cast<int>(model.links().size());
  for (int a = 0; a < n; ++a) {
    if (model.links()[a].collisions.empty()) continue;
    for (int b = a + 1; b < n; ++b) {
      if (model.links()[b].collisions.empty()) continue;
      pairs.push_back({a, b, adjacent(model, a, b) ? Reason::Adjacent : Reason::Enabled});
    }
  }

  // A pair that touches only in a sliver of joint space (the gripper folded onto the
  // shoulder) is easily missed by every sample; one that merely comes close in some sample is
  // kept, because disabling a pair that can touch lets a planner pass through the robot.
  // A mesh is first tried as its hull, which holds it: hulls apart by the margin, meshes too,
  // so the meshes' BVHs are walked only where the hulls meet, and a distance is taken between
  // hulls (never more than the meshes'), which can only keep a pair enabled that the meshes
  // alone would have disabled. Sampling a meshed arm so takes seconds instead of minutes.
  RobotBodies bodies(model);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<int> hits(pairs.size(), 0);
  std::vector<char> came_close(pairs.size(), 0);
  std::mt19937_64 rng(seed);
  const auto& vars = model.variable_joints();
  Eigen::VectorXd q = model.neutral_positions();
  fcl::CollisionRequestd request;
  fcl::DistanceRequestd distance_request;
  const fcl::Vector3d margin = fcl::Vector3d::Constant(kNeverMargin);
  for (int s = 0; s < samples; ++s) {
    for (int v = 0; v < model.variable_count(); ++v) {
      const Joint& j = model.joints()[vars[v]];
      q[v] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    model.link_transforms(q, poses);
    bodies.update(Eigen::Isometry3d::Identity(), poses);
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      if (pairs[p].reason != Reason::Enabled) continue;
      bool touching = false;
      for (const auto& ba : bodies.bodies()) {
        if (ba.link != pairs[p].first) continue;
        fcl::AABBd near_a = ba.object->getAABB();
        near_a.expand(margin);
        for (const auto& bb : bodies.bodies()) {
          if (bb.link != pairs[p].second || touching) continue;
          if (!near_a.overlap(bb.object->getAABB())) continue;
          const auto* outer_a = ba.hull ? ba.hull.get() : ba.object.get();
          const auto* outer_b = bb.hull ? bb.hull.get() : bb.object.get();
          fcl::CollisionResultd outer;
          if (fcl::collide(outer_a, outer_b, request, outer) > 0) {
            came_close[p] = 1;
            fcl::CollisionResultd result;
            touching = (outer_a == ba.object.get() && outer_b == bb.object.get()) ||
                       fcl::collide(ba.object.get(), bb.object.get(), request, result) > 0;
          } else if (!came_close[p]) {
            fcl::DistanceResultd distance;
            fcl::distance(outer_a, outer_b, distance_request, distance);
            came_close[p] = distance.min_distance < kNeverMargin ? 1 : 0;
          }
        }
      }
      hits[p] += touching ? 1 : 0;
    }
    if (progress && ((s + 1) % 100 == 0 || s + 1 == samples)) progress(s + 1);
  }
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    auto& pair = pairs[p];
    if (pair.reason != Reason::Enabled) continue;
    // Without samples there is no evidence to disable anything on.
    if (samples > 0 && hits[p] == 0 && !came_close[p]) pair.reason = Reason::Never;
    else if (samples > 0 && hits[p] >= samples * 95 / 100) pair.reason = Reason::Always;
  }
  return SelfCollisionMatrix::from_pairs(n, std::move(pairs));
}

SelfCollisionMatrix SelfCollisionMatrix::from_pairs(int link_count, std::vector<Pair> pairs) {
  SelfCollisionMatrix m;
  m.enabled_.assign(link_count, std::vector<char>(link_count, 0));
  for (const auto& p : pairs) {
    if (p.first < 0 || p.second < 0 || p.first >= link_count || p.second >= link_count || p.first == p.second) {
      throw SimError("self-collision pair of links " + std::to_string(p.first) + " and " + std::to_string(p.second) +
                     " in a robot of " + std::to_string(link_count) + " links");
    }
    if (p.reason == Reason::Enabled) m.enabled_[p.first][p.second] = m.enabled_[p.second][p.first] = 1;
  }
  m.pairs_ = std::move(pairs);
  return m;
}

bool SelfCollisionMatrix::enabled(int first, int second) const {
  // A matrix computed for another robot would otherwise be read out of bounds.
  const int n = static_cast<int>(enabled_.size());
  if (first < 0 || second < 0 || first >= n || second >= n) {
    throw SimError("self-collision matrix of " + std::to_string(n) + " links asked about links " +
                   std::to_string(first) + " and " + std::to_string(second));
  }
  return enabled_[first][second] != 0;
}

int SelfCollisionMatrix::enabled_count() const {
  int count = 0;
  for (const auto& p : pairs_) count += p.reason == Reason::Enabled ? 1 : 0;
  return count;
}

}  // namespace saycan::sim
