// How an object lies in a drawer so that the robot's hand can take it out from above, and put
// it in: opening brings out only a shallow strip of the floor from under the counter top, and
// the hand must fit there between the drawer's walls and clear of the counter top's edge.
#pragma once

#include "sim/gripper_reach.hpp"
#include "sim/scene.hpp"

#include <Eigen/Core>

namespace saycan::sim {

struct DrawerPlacement {
  double heading = 0.0;  // of a box about the vertical; a round object lies any way
  Eigen::Vector2d half;  // its footprint's half-extents along the world's axes, so turned
  Surface floor;         // what its footprint stays within, in the drawer's closed coordinates
};

// A box lies across the pull axis where the hand fits that way: it then lies wholly in the
// strip, and the fingers close along the axis. A hand too wide for that, between the front wall
// and the counter top, takes the box laid along the axis, closing the fingers across the
// drawer. Where neither fits, the floor left is empty.
DrawerPlacement drawer_placement(const Drawer& drawer, const SceneObject& object, const GripperReach& hand);

}  // namespace saycan::sim
