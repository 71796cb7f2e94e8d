#include "sim/drawer_placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace saycan::sim {
namespace {

// What the hand lifts out keeps a centimetre more out of the drawer than the furniture over it.
constexpr double kMargin = 0.01;
constexpr double kSlack = 5e-4;

struct Lay {
  DrawerPlacement placement;
  double room = 0.0;  // m the centre may move along its tighter axis (negative: it does not fit)
};

Lay lay(const Drawer& drawer, const SceneObject& object, const GripperReach& hand, bool fingers_along_pull) {
  const int along = std::abs(drawer.axis.y()) >= std::abs(drawer.axis.x()) ? 1 : 0;
  const int side = 1 - along;
  Lay out;
  DrawerPlacement& p = out.placement;
  if (object.shape.kind == Shape::Kind::Box) {
    // The fingers close across the box's narrow side.
    const double pull = std::atan2(drawer.axis.y(), drawer.axis.x());
    const bool long_side_x = object.shape.dimensions.x() >= object.shape.dimensions.y();
    p.heading = long_side_x == fingers_along_pull ? pull + 0.5 * std::numbers::pi : pull;
  }
  p.half = object.footprint(p.heading);
  const double hand_along = fingers_along_pull ? hand.half_width : hand.half_depth;
  const double hand_side = fingers_along_pull ? hand.half_depth : hand.half_width;

  // How far the centre keeps from the floor's edges, and how far in from its front edge it
  // may go before the hand or the object meets the furniture over the drawer or its back wall.
  const DrawerClearance& clear = drawer.clearance;
  const Surface& in = drawer.interior;
  const double width = in.max[side] - in.min[side], depth = in.max[along] - in.min[along];
  double keep_along = std::max(p.half[along], hand_along - clear.wall_gap);
  double keep_side = std::max(p.half[side], hand_side - clear.wall_gap);
  double reach_in =
      std::min(drawer.travel - clear.covered - kMargin - std::max(hand_along, p.half[along]), depth - keep_along);
  out.room = std::min(reach_in - keep_along, width - 2.0 * keep_side);
  // Where the hand does not fit, the object lies as near fitting as it comes: midway between
  // the bounds it cannot keep both of, within a millimetre.
  if (reach_in < keep_along) {
    const double middle = 0.5 * (keep_along + reach_in);
    keep_along = middle - kSlack;
    reach_in = middle + kSlack;
  }
  keep_side = std::min(keep_side, 0.5 * width - kSlack);

  p.floor = in;
  p.floor.min[side] = in.min[side] + keep_side - p.half[side];
  p.floor.max[side] = in.max[side] - keep_side + p.half[side];
  if (drawer.axis[along] < 0) {
    p.floor.min[along] = in.min[along] + keep_along - p.half[along];
    p.floor.max[along] = in.min[along] + reach_in + p.half[along];
  } else {
    p.floor.max[along] = in.max[along] - keep_along + p.half[along];
    p.floor.min[along] = in.max[along] - reach_in - p.half[along];
  }
  return out;
}

}  // namespace

DrawerPlacement drawer_placement(const Drawer& drawer, const SceneObject& object, const GripperReach& hand) {
  const Lay lying_across = lay(drawer, object, hand, true);
  if (lying_across.room >= 0.0) return lying_across.placement;
  const Lay lying_along = lay(drawer, object, hand, false);
  return lying_along.room > lying_across.room ? lying_along.placement : lying_across.placement;
}

}  // namespace saycan::sim
