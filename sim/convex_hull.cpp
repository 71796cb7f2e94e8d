#include "sim/convex_hull.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace saycan::sim {
namespace {

using Eigen::Vector3d;

// A binary STL stores floats, so vertices that should be coplanar are off by about 1e-7 of the
// mesh's size; a tolerance well above that keeps such a face one face rather than a fan of
// slivers, and the growth at the end makes up for the points it lets stand just outside.
constexpr double kRelativeTolerance = 1e-6;

struct Face {
  std::array<int, 3> v;
  Vector3d normal;
  double offset = 0.0;  // normal . x == offset on the face's plane
  std::vector<int> outside;
  bool alive = true;

  double distance(const Vector3d& p) const { return normal.dot(p) - offset; }
};

std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

class Quickhull {
 public:
  Quickhull(const std::vector<Vector3d>& points, double tolerance) : p_(points), eps_(tolerance) {}

  // Builds from the tetrahedron i0..i3; false if the horizon of some point was not one loop
  // (the faces near it are then not a convex surface any more).
  bool build(int i0, int i1, int i2, int i3) {
    if (Face probe = make_face(i0, i1, i2); probe.distance(p_[i3]) > 0) std::swap(i1, i2);
    const std::array<std::array<int, 3>, 4> tetra{{{i0, i1, i2}, {i0, i3, i1}, {i1, i3, i2}, {i2, i3, i0}}};
    for (const auto& t : tetra) add_face(t[0], t[1], t[2]);
    std::vector<int> rest;
    for (int i = 0; i < static_cast<int>(p_.size()); ++i) {
      if (i != i0 && i != i1 && i != i2 && i != i3) rest.push_back(i);
    }
    assign(rest, {0, 1, 2, 3});
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      // Faces made later are appended, so this one pass reaches them too.
      while (faces_[f].alive && !faces_[f].outside.empty()) {
        if (!add_point(static_cast<int>(f))) return false;
      }
    }
    return true;
  }

  ConvexHull result() const {
    ConvexHull hull;
    hull.dimension = 3;
    std::vector<int> index(p_.size(), -1);
    for (const auto& f : faces_) {
      if (!f.alive) continue;
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        int& i = index[static_cast<std::size_t>(f.v[k])];
        if (i < 0) {
          i = static_cast<int>(hull.vertices.size());
          hull.vertices.push_back(p_[static_cast<std::size_t>(f.v[k])]);
        }
        t[k] = i;
      }
      hull.triangles.push_back(t);
    }
    return hull;
  }

 private:
  Face make_face(int a, int b, int c) const {
    Face f;
    f.v = {a, b, c};
    const Vector3d& pa = p_[a];
    f.normal = (p_[b] - pa).cross(p_[c] - pa).normalized();
    f.offset = f.normal.dot((pa + p_[b] + p_[c]) / 3.0);
    return f;
  }

  int add_face(int a, int b, int c) {
    const int id = static_cast<int>(faces_.size());
    faces_.push_back(make_face(a, b, c));
    edges_[edge_key(a, b)] = id;
    edges_[edge_key(b, c)] = id;
    edges_[edge_key(c, a)] = id;
    return id;
  }

  // Gives each point to the new face it lies farthest outside of; points inside all are done.
  void assign(const std::vector<int>& points, const std::vector<int>& candidates) {
    for (int i : points) {
      int best = -1;
      double best_distance = eps_;
      for (int f : candidates) {
        const double d = faces_[f].distance(p_[i]);
        if (d > best_distance) {
          best_distance = d;
          best = f;
        }
      }
      if (best >= 0) faces_[best].outside.push_back(i);
    }
  }

  bool add_point(int start) {
    auto& outside = faces_[start].outside;
    const int apex = *std::max_element(outside.begin(), outside.end(), [&](int a, int b) {
      return faces_[start].distance(p_[a]) < faces_[start].distance(p_[b]);
    });
    // The faces the apex sees, reached from `start` across edges.
    std::vector<int> visible{start};
    std::unordered_set<int> seen{start};
    for (std::size_t k = 0; k < visible.size(); ++k) {
      const auto v = faces_[visible[k]].v;
      for (int e = 0; e < 3; ++e) {
        const int n = neighbour(v[e], v[(e + 1) % 3]);
        if (n < 0) return false;
        if (seen.count(n) || !(faces_[n].distance(p_[apex]) > eps_)) continue;
        seen.insert(n);
        visible.push_back(n);
      }
    }
    std::vector<std::pair<int, int>> horizon;
    for (int f : visible) {
      const auto v = faces_[f].v;
      for (int e = 0; e < 3; ++e) {
        const int a = v[e], b = v[(e + 1) % 3];
        if (!seen.count(neighbour(a, b))) horizon.emplace_back(a, b);
      }
    }
    if (!is_one_loop(horizon)) return false;
    std::vector<int> orphans;
    for (int f : visible) {
      auto& face = faces_[f];
      face.alive = false;
      orphans.insert(orphans.end(), face.outside.begin(), face.outside.end());
      face.outside.clear();
      for (int e = 0; e < 3; ++e) edges_.erase(edge_key(face.v[e], face.v[(e + 1) % 3]));
    }
    std::vector<int> made;
    for (auto [a, b] : horizon) made.push_back(add_face(a, b, apex));
    orphans.erase(std::remove(orphans.begin(), orphans.end(), apex), orphans.end());
    assign(orphans, made);
    return true;
  }

  // The face across the edge a -> b of another face; -1 if the surface is not closed there.
  int neighbour(int a, int b) const {
    auto it = edges_.find(edge_key(b, a));
    return it == edges_.end() ? -1 : it->second;
  }

  static bool is_one_loop(const std::vector<std::pair<int, int>>& edges) {
    if (edges.size() < 3) return false;
    std::unordered_map<int, int> next;
    for (auto [a, b] : edges) {
      if (!next.emplace(a, b).second) return false;
    }
    int at = edges.front().first;
    for (std::size_t k = 0; k < edges.size(); ++k) {
      auto it = next.find(at);
      if (it == next.end()) return false;
      at = it->second;
    }
    return at == edges.front().first && next.size() == edges.size();
  }

  const std::vector<Vector3d>& p_;
  const double eps_;
  std::vector<Face> faces_;
  std::unordered_map<std::uint64_t, int> edges_;  // directed edge -> the face it runs along
};

// Scales the hull about its centre just enough that every point lies inside every face; false
// if some face does not have the centre clearly behind it (a hull too thin to trust).
bool grow_to_hold(ConvexHull& hull, const std::vector<Vector3d>& points) {
  Vector3d centre = Vector3d::Zero();
  for (const auto& v : hull.vertices) centre += v;
  centre /= static_cast<double>(hull.vertices.size());
  double scale = 0.0;
  for (const auto& t : hull.triangles) {
    const Vector3d& a = hull.vertices[t[0]];
    const Vector3d n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
    const double offset = n.dot(a);
    const double depth = offset - n.dot(centre);  // > 0: the centre is inside
    if (!(depth > 0)) return false;
    double excess = 0.0;
    for (const auto& p : points) excess = std::max(excess, n.dot(p) - offset);
    scale = std::max(scale, excess / depth);
  }
  if (scale <= 0.0) return true;
  // A little more than enough, so that rounding in the scaling cannot leave a point out.
  const double factor = 1.0 + 2.0 * scale + 4.0 * std::numeric_limits<double>::epsilon();
  for (auto& v : hull.vertices) v = centre + factor * (v - centre);
  return true;
}

// The points' hull in the plane through them, as an ordered polygon (Andrew's monotone chain).
ConvexHull flat_hull(const std::vector<Vector3d>& points, const Vector3d& origin, const Vector3d& normal, double eps) {
  const Vector3d u = normal.unitOrthogonal(), w = normal.cross(u);
  std::vector<Eigen::Vector2d> q;
  for (const auto& p : points) q.emplace_back(u.dot(p - origin), w.dot(p - origin));
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return q[a].x() < q[b].x() || (q[a].x() == q[b].x() && q[a].y() < q[b].y()); });
  auto cross = [&](int o, int a, int b) {
    return (q[a] - q[o]).x() * (q[b] - q[o]).y() - (q[a] - q[o]).y() * (q[b] - q[o]).x();
  };
  std::vector<int> chain;
  auto sweep = [&](auto begin, auto end, std::size_t floor) {
    for (auto it = begin; it != end; ++it) {
      while (chain.size() >= floor + 2) {
        const int o = chain[chain.size() - 2], a = chain.back();
        // Turns that are not clearly to the left drop the middle point: collinear ones too.
        if (cross(o, a, *it) > eps * (q[a] - q[o]).norm()) break;
        chain.pop_back();
      }
      chain.push_back(*it);
    }
  };
  sweep(order.begin(), order.end(), 0);
  const std::size_t lower = chain.size() - 1;
  chain.pop_back();
  sweep(order.rbegin(), order.rend(), lower);
  chain.pop_back();
  ConvexHull hull;
  hull.dimension = 2;
  for (int i : chain) hull.vertices.push_back(points[static_cast<std::size_t>(i)]);
  return hull;
}

}  // namespace

ConvexHull convex_hull(std::span<const Eigen::Vector3d> input) {
  std::vector<Vector3d> points;
  points.reserve(input.size());
  for (const auto& p : input) {
    if (p.allFinite()) points.push_back(p);
  }
  ConvexHull hull;
  if (points.empty()) return hull;

  Vector3d lo = points[0], hi = points[0];
  std::array<int, 6> extreme{};
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    for (int a = 0; a < 3; ++a) {
      if (points[i][a] < points[extreme[2 * a]][a]) extreme[2 * a] = i;
      if (points[i][a] > points[extreme[2 * a + 1]][a]) extreme[2 * a + 1] = i;
    }
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  const double eps = std::max(kRelativeTolerance * (hi - lo).norm(),
                              8 * std::numeric_limits<double>::epsilon() * hi.cwiseAbs().maxCoeff());

  // The farthest pair of the extreme points, then the point farthest from their line, then the
  // one farthest from their plane: the first that is not clearly away says the set is flatter.
  int i0 = extreme[0], i1 = extreme[1];
  for (int a : extreme) {
    for (int b : extreme) {
      if ((points[a] - points[b]).squaredNorm() > (points[i0] - points[i1]).squaredNorm()) {
        i0 = a;
        i1 = b;
      }
    }
  }
  if ((points[i1] - points[i0]).norm() <= eps) {
    hull.dimension = 0;
    hull.vertices = {points[i0]};
    return hull;
  }
  const Vector3d axis = (points[i1] - points[i0]).normalized();
  int i2 = -1;
  double far = eps;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const double d = (points[i] - points[i0]).cross(axis).norm();
    if (d > far) {
      far = d;
      i2 = i;
    }
  }
  if (i2 < 0) {
    auto along = [&](const Vector3d& p) { return axis.dot(p - points[i0]); };
    const auto [min, max] = std::minmax_element(points.begin(), points.end(),
                                                [&](const auto& a, const auto& b) { return along(a) < along(b); });
    hull.dimension = 1;
    hull.vertices = {*min, *max};
    return hull;
  }
  const Vector3d normal = (points[i1] - points[i0]).cross(points[i2] - points[i0]).normalized();
  int i3 = -1;
  far = eps;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const double d = std::abs(normal.dot(points[i] - points[i0]));
    if (d > far) {
      far = d;
      i3 = i;
    }
  }
  if (i3 < 0) return flat_hull(points, points[i0], normal, eps);

  Quickhull q(points, eps);
  if (!q.build(i0, i1, i2, i3)) return hull;
  hull = q.result();
  if (!is_closed_hull(hull) || !grow_to_hold(hull, points)) return ConvexHull{};
  return hull;
}

bool is_closed_hull(const ConvexHull& hull) {
  const int n = static_cast<int>(hull.vertices.size());
  if (hull.dimension != 3 || n < 4 || hull.triangles.size() < 4) return false;
  std::unordered_set<std::uint64_t> edges;
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (const auto& t : hull.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n || t[k] == t[(k + 1) % 3]) return false;
      used[static_cast<std::size_t>(t[k])] = 1;
      if (!edges.insert(edge_key(t[k], t[(k + 1) % 3])).second) return false;
    }
  }
  for (std::uint64_t e : edges) {
    const auto a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
    if (!edges.count(edge_key(b, a))) return false;
  }
  return std::all_of(used.begin(), used.end(), [](char u) { return u != 0; });
}

}  // namespace saycan::sim
