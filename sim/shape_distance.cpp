#include "sim/shape_distance.hpp"

#include <algorithm>

namespace saycan::sim {

double shape_distance(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b,
                      const fcl::DistanceRequestd& request) {
  const auto once = [](const fcl::CollisionObjectd* x, const fcl::CollisionObjectd* y, const fcl::DistanceRequestd& r) {
    fcl::DistanceResultd result;
    fcl::distance(x, y, r, result);
    return result.min_distance;
  };
  double d = once(a, b, request);
  if (d <= 0.0) return d;
  if (a->getObjectType() == fcl::OT_BVH && b->getObjectType() == fcl::OT_BVH) return d;  // triangles only, no GJK
  fcl::DistanceRequestd independent = request;
  independent.gjk_solver_type = fcl::GST_INDEP;
  for (double other : {once(b, a, request), once(a, b, independent), once(b, a, independent)}) d = std::min(d, other);
  return d;
}

}  // namespace saycan::sim
