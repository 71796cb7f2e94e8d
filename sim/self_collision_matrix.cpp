#include "sim/self_collision_matrix.hpp"

#include "sim/robot_bodies.hpp"

#include <fcl/narrowphase/collision.h>

#include <random>

namespace saycan::sim {
namespace {

// Links joined by a joint are adjacent, and so are links joined through links that have no
// geometry (a tool frame, a mount), because nothing between them could keep them apart.
bool adjacent(const RobotModel& model, int a, int b) {
  for (int from : {a, b}) {
    const int to = from == a ? b : a;
    for (int l = from; l >= 0;) {
      const int pj = model.links()[l].parent_joint;
      if (pj < 0) break;
      l = model.joints()[pj].parent_link;
      if (l == to) return true;
      if (!model.links()[l].collisions.empty()) break;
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
  SelfCollisionMatrix m;
  const int n = static_cast<int>(model.links().size());
  m.enabled_.assign(n, std::vector<char>(n, 0));
  for (int a = 0; a < n; ++a) {
    if (model.links()[a].collisions.empty()) continue;
    for (int b = a + 1; b < n; ++b) {
      if (model.links()[b].collisions.empty()) continue;
      m.pairs_.push_back({a, b, adjacent(model, a, b) ? Reason::Adjacent : Reason::Enabled});
    }
  }

  RobotBodies bodies(model);
  std::vector<Eigen::Isometry3d> poses;
  std::vector<int> hits(m.pairs_.size(), 0);
  std::mt19937_64 rng(seed);
  const auto& vars = model.variable_joints();
  Eigen::VectorXd q = model.neutral_positions();
  fcl::CollisionRequestd request;
  for (int s = 0; s < samples; ++s) {
    for (int v = 0; v < model.variable_count(); ++v) {
      const Joint& j = model.joints()[vars[v]];
      q[v] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    model.link_transforms(q, poses);
    bodies.update(Eigen::Isometry3d::Identity(), poses);
    for (std::size_t p = 0; p < m.pairs_.size(); ++p) {
      if (m.pairs_[p].reason != Reason::Enabled) continue;
      bool touching = false;
      for (const auto& ba : bodies.bodies()) {
        if (ba.link != m.pairs_[p].first) continue;
        for (const auto& bb : bodies.bodies()) {
          if (bb.link != m.pairs_[p].second || touching) continue;
          fcl::CollisionResultd result;
          touching = fcl::collide(ba.object.get(), bb.object.get(), request, result) > 0;
        }
      }
      hits[p] += touching ? 1 : 0;
    }
  }
  for (std::size_t p = 0; p < m.pairs_.size(); ++p) {
    auto& pair = m.pairs_[p];
    if (pair.reason != Reason::Enabled) continue;
    if (hits[p] == 0) pair.reason = Reason::Never;
    else if (hits[p] >= samples * 95 / 100) pair.reason = Reason::Always;
    if (pair.reason == Reason::Enabled) m.enabled_[pair.first][pair.second] = m.enabled_[pair.second][pair.first] = 1;
  }
  return m;
}

bool SelfCollisionMatrix::enabled(int first, int second) const { return enabled_[first][second] != 0; }

int SelfCollisionMatrix::enabled_count() const {
  int count = 0;
  for (const auto& p : pairs_) count += p.reason == Reason::Enabled ? 1 : 0;
  return count;
}

}  // namespace saycan::sim
