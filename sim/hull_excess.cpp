#include "sim/hull_excess.hpp"

#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>

namespace saycan::sim {

double hull_excess(const Shape& mesh, double spacing) {
  const auto* hull = dynamic_cast<const fcl::Convexd*>(mesh.hull.get());
  if (hull == nullptr || !mesh.geometry) return 0.0;
  // A point is a sphere too small to matter; the distance is from its surface, so its radius
  // is added back.
  constexpr double kPoint = 1e-9;
  const fcl::CollisionObjectd target(mesh.geometry);
  fcl::CollisionObjectd probe(std::make_shared<fcl::Sphered>(kPoint));
  const fcl::DistanceRequestd request;
  const auto& vertices = hull->getVertices();
  const auto& faces = hull->getFaces();
  double worst = 0.0;
  for (std::size_t at = 0; at < faces.size(); at += static_cast<std::size_t>(faces[at]) + 1) {
    // Triangles only (the hulls this project makes): a barycentric grid fine enough that no
    // two neighbours are farther apart than `spacing`.
    if (faces[at] != 3) continue;
    const Eigen::Vector3d& a = vertices[faces[at + 1]];
    const Eigen::Vector3d& b = vertices[faces[at + 2]];
    const Eigen::Vector3d& c = vertices[faces[at + 3]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n) + (c - a) * (static_cast<double>(j) / n);
        probe.setTranslation(p);
        probe.computeAABB();
        fcl::DistanceResultd result;
        // Points on the mesh (the hull's own vertices) may come out as touching: nothing beyond.
        if (fcl::distance(&probe, &target, request, result) > 0.0)
          worst = std::max(worst, result.min_distance + kPoint);
      }
    }
  }
  return worst;
}

}  // namespace saycan::sim
