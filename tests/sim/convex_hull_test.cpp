// The hull that stands for a mesh in the planning loop must hold every point of it (else a
// state it finds free could collide), be convex and closed (what FCL's Convex assumes), and
// come out sensibly from what meshes hold: repeated, coplanar, collinear and flat vertex sets.
#include "sim/convex_hull.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace saycan::sim;
using Eigen::Vector3d;

namespace {

struct Plane {
  Vector3d normal;
  double offset;
};

std::vector<Plane> planes_of(const ConvexHull& hull) {
  std::vector<Plane> planes;
  for (const auto& t : hull.triangles) {
    const Vector3d& a = hull.vertices[t[0]];
    const Vector3d n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
    planes.push_back({n, n.dot(a)});
  }
  return planes;
}

// How far `p` lies outside the farthest face plane (negative inside).
double outside_by(const std::vector<Plane>& planes, const Vector3d& p) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& plane : planes) worst = std::max(worst, plane.normal.dot(p) - plane.offset);
  return worst;
}

void expect_solid_holding(const ConvexHull& hull, const std::vector<Vector3d>& points) {
  ASSERT_EQ(hull.dimension, 3);
  EXPECT_TRUE(is_closed_hull(hull));
  // Euler's formula for a closed surface of genus 0.
  EXPECT_EQ(static_cast<int>(hull.vertices.size()) - 3 * static_cast<int>(hull.triangles.size()) / 2 +
                static_cast<int>(hull.triangles.size()),
            2);
  const auto planes = planes_of(hull);
  for (const auto& p : points) EXPECT_LE(outside_by(planes, p), 1e-12) << p.transpose();
  // Convex up to the tolerance within which points count as on a face (1e-6 of the size).
  Vector3d lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (const auto& v : hull.vertices) EXPECT_LE(outside_by(planes, v), 1e-6 * (hi - lo).norm());
}

std::vector<Vector3d> lattice(int n, double size) {
  std::vector<Vector3d> points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) points.emplace_back(size * i / (n - 1), size * j / (n - 1), size * k / (n - 1));
  return points;
}

}  // namespace

TEST(ConvexHull, CubeLatticeKeepsOnlyTheCorners) {
  // Every point but the corners lies on a face, an edge or inside: all coplanar or collinear.
  auto points = lattice(7, 0.3);
  points.push_back(points.front());  // a duplicate
  const auto hull = convex_hull(points);
  expect_solid_holding(hull, points);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
}

TEST(ConvexHull, RandomCloudIsHeldAndConvex) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 0.1);
  std::vector<Vector3d> points;
  for (int i = 0; i < 3000; ++i) points.emplace_back(g(rng), g(rng), 0.5 * g(rng));
  expect_solid_holding(convex_hull(points), points);
}

TEST(ConvexHull, FinelyTessellatedCylinderAndSphere) {
  // What a meshed link is made of: many points on one circle, cospherical points, caps.
  std::vector<Vector3d> cylinder, sphere;
  for (int i = 0; i < 240; ++i) {
    const double a = 2 * M_PI * i / 240;
    for (double z : {-0.1, -0.05, 0.0, 0.05, 0.1}) cylinder.emplace_back(0.05 * std::cos(a), 0.05 * std::sin(a), z);
    for (int j = 1; j < 20; ++j) {
      const double t = M_PI * j / 20;
      sphere.emplace_back(0.04 * std::sin(t) * std::cos(a), 0.04 * std::sin(t) * std::sin(a), 0.04 * std::cos(t));
    }
  }
  cylinder.emplace_back(0, 0, 0.1);
  cylinder.emplace_back(0, 0, -0.1);
  const auto c = convex_hull(cylinder);
  expect_solid_holding(c, cylinder);
  // The two rims; a point of the rings between that came in before the rims stays a vertex,
  // on the side (faces are not merged), but no more than some.
  EXPECT_GE(c.vertices.size(), 480u);
  EXPECT_LE(c.vertices.size(), 720u);
  expect_solid_holding(convex_hull(sphere), sphere);
}

TEST(ConvexHull, FloatRoundedVerticesStayHeld) {
  // A binary STL's floats put coplanar points off their plane by about 1e-8 m: the hull must
  // still hold every one of them, not just come close.
  auto points = lattice(9, 0.25);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-3e-8, 3e-8);
  for (auto& p : points) p += Vector3d(jitter(rng), jitter(rng), jitter(rng));
  const auto hull = convex_hull(points);
  expect_solid_holding(hull, points);
  EXPECT_LE(hull.vertices.size(), 40u);  // not a fan of slivers over every face
}

TEST(ConvexHull, DegenerateSetsSayWhatTheyAre) {
  EXPECT_EQ(convex_hull(std::vector<Vector3d>{}).dimension, -1);

  const std::vector<Vector3d> same(5, Vector3d(0.1, 0.2, 0.3));
  const auto point = convex_hull(same);
  EXPECT_EQ(point.dimension, 0);
  ASSERT_EQ(point.vertices.size(), 1u);
  EXPECT_TRUE(point.vertices[0].isApprox(same[0]));

  std::vector<Vector3d> line;
  for (int i = 0; i <= 10; ++i) line.push_back(Vector3d(1, 1, 1) * (0.1 * i - 0.3));
  line.push_back(line[4]);
  const auto segment = convex_hull(line);
  EXPECT_EQ(segment.dimension, 1);
  ASSERT_EQ(segment.vertices.size(), 2u);
  EXPECT_NEAR((segment.vertices[0] - segment.vertices[1]).norm(), std::sqrt(3.0), 1e-12);

  std::vector<Vector3d> plane;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) plane.emplace_back(0.1 * i, 0.05 * j, 0.2 + 1e-12 * i);
  const auto flat = convex_hull(plane);
  EXPECT_EQ(flat.dimension, 2);
  EXPECT_EQ(flat.vertices.size(), 4u);  // the square's corners, not the points on its sides
  EXPECT_TRUE(flat.triangles.empty());
  EXPECT_FALSE(is_closed_hull(flat));

  // Four points in general position: the smallest solid.
  const std::vector<Vector3d> tetra{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto t = convex_hull(tetra);
  expect_solid_holding(t, tetra);
  EXPECT_EQ(t.triangles.size(), 4u);
}

TEST(ConvexHull, NonFinitePointsAreIgnored) {
  auto points = lattice(3, 1.0);
  points.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  points.emplace_back(std::numeric_limits<double>::infinity(), 0, 0);
  const auto hull = convex_hull(points);
  ASSERT_EQ(hull.dimension, 3);
  EXPECT_EQ(hull.vertices.size(), 8u);
  for (const auto& v : hull.vertices) EXPECT_TRUE(v.allFinite());
}

TEST(ConvexHull, ClosedHullCheckRefusesBrokenSurfaces) {
  auto hull = convex_hull(lattice(2, 1.0));
  ASSERT_TRUE(is_closed_hull(hull));
  auto open = hull;
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed_hull(open));
  auto bad_index = hull;
  bad_index.triangles[0][1] = 99;
  EXPECT_FALSE(is_closed_hull(bad_index));
  auto repeated = hull;
  repeated.triangles[0][1] = repeated.triangles[0][0];
  EXPECT_FALSE(is_closed_hull(repeated));
  auto unused = hull;
  unused.vertices.emplace_back(5, 5, 5);
  EXPECT_FALSE(is_closed_hull(unused));
}
