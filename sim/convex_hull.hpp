// The convex hull of a point set in 3-D (quickhull), for the fast collision geometry of a
// meshed link: a hull holds its mesh, so a state that the hull finds free the mesh finds free
// too. Tolerant of what meshes hold: duplicate and nearly coplanar vertices, flat or collinear
// sets, a single point. Points within a tolerance of a face count as on it; the hull is then
// grown about its centre just enough that every input point lies inside it, so that it still
// holds the mesh exactly.
#pragma once

#include <Eigen/Core>

#include <array>
#include <span>
#include <vector>

namespace saycan::sim {

struct ConvexHull {
  // 3: a solid with triangles; 2: a flat polygon (vertices in order about the plane's normal);
  // 1: a segment (its two ends); 0: one point; -1: no points, or a set the algorithm could not
  // close into a solid (then no hull is used and the mesh stands as it is).
  int dimension = -1;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside; solids only
};

// Non-finite points are ignored.
ConvexHull convex_hull(std::span<const Eigen::Vector3d> points);

// Whether `hull` is a closed solid: at least four vertices, every triangle's indices valid and
// distinct, every edge shared by exactly two triangles in opposite directions, every vertex
// used. The hull cache refuses a file that fails it.
bool is_closed_hull(const ConvexHull& hull);

}  // namespace saycan::sim
