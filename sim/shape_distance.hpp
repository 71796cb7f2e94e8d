// The distance between two FCL collision objects, made reliable for the shapes a robot and a
// kitchen are built from.
#pragma once

#include <fcl/narrowphase/distance.h>

namespace saycan::sim {

// FCL 0.7's libccd GJK stops short on shapes with parallel faces or axes, the common case
// of boxes and cylinders standing upright (fcl issue #508): a box 0.5 m from the chassis
// came out at 0.66 m, in one argument order only, and aligned cylinders fare as badly. Each
// answer is the distance between two points of the shapes, so it is never too small: the
// least of both solvers in both orders is right wherever one of them is. Zero or less when
// they meet.
double shape_distance(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b,
                      const fcl::DistanceRequestd& request = fcl::DistanceRequestd());

}  // namespace saycan::sim
