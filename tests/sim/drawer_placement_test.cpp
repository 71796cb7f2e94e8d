// Where things lie in the drawer for hands of each width: the shipped hand takes boxes laid
// across the pull axis, as the kitchen always laid them; a hand too wide to fit between the
// front wall and the counter top that way takes them laid along it. The room the drawer leaves
// comes from its walls and the counter over it.
#include "sim/drawer_placement.hpp"
#include "sim/drawer_clearance.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

using namespace saycan::sim;
using saycan::test::shipped_scene;

namespace {

// The centre's range along x (0) or y (1): the floor less the footprint.
double centre_min(const DrawerPlacement& p, int axis) { return p.floor.min[axis] + p.half[axis]; }
double centre_max(const DrawerPlacement& p, int axis) { return p.floor.max[axis] - p.half[axis]; }

GripperReach hand(double half_width, double half_depth) { return {0.07, 0.01, half_width, half_depth}; }

const Drawer& drawer() { return shipped_scene().drawers().front(); }

TEST(DrawerPlacement, TheShippedHandTakesABoxLaidAcross) {
  // Its palm spreads 7 cm along the pull axis: 5 cm past the floor's front edge reaches the
  // front wall, and 8 cm in brings it under the counter top.
  const auto p = drawer_placement(drawer(), shipped_scene().object("energy bar"), hand(0.07, 0.025));
  EXPECT_NEAR(std::remainder(p.heading, std::numbers::pi), 0.0, 1e-9);  // long side along x, across the pull
  EXPECT_NEAR(p.half.x(), 0.065, 1e-9);
  EXPECT_NEAR(centre_min(p, 1), drawer().interior.min.y() + 0.05, 1e-9);
  EXPECT_NEAR(centre_max(p, 1), drawer().interior.min.y() + 0.08, 1e-9);
  EXPECT_NEAR(centre_min(p, 0), drawer().interior.min.x() + 0.065, 1e-9);
}

TEST(DrawerPlacement, AWideHandTakesABoxLaidAlongThePull) {
  const auto p = drawer_placement(drawer(), shipped_scene().object("energy bar"), hand(0.1, 0.04));
  EXPECT_NEAR(std::abs(std::remainder(p.heading, std::numbers::pi)), 0.5 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(p.half.y(), 0.065, 1e-9);
  // Across the drawer the hand's width keeps the centre 8 cm in from each side's floor edge.
  EXPECT_NEAR(centre_min(p, 0), drawer().interior.min.x() + 0.08, 1e-9);
  EXPECT_NEAR(centre_max(p, 0), drawer().interior.max.x() - 0.08, 1e-9);
  // The box itself keeps out from under the counter top, whose edge is 16 cm in when open.
  EXPECT_NEAR(centre_max(p, 1) + p.half.y(), drawer().interior.min.y() + drawer().travel - 0.05, 1e-9);
  EXPECT_LT(centre_min(p, 1), centre_max(p, 1));
}

TEST(DrawerPlacement, ARoundThingLiesWhereTheNarrowerWayFits) {
  const auto apple = shipped_scene().object("apple");
  const auto shipped = drawer_placement(drawer(), apple, hand(0.07, 0.025));
  const auto wide = drawer_placement(drawer(), apple, hand(0.1, 0.04));
  EXPECT_NEAR(centre_max(shipped, 1), drawer().interior.min.y() + 0.08, 1e-9);
  EXPECT_NEAR(centre_max(wide, 1), drawer().interior.min.y() + 0.11, 1e-9);
  EXPECT_NEAR(centre_min(wide, 0), drawer().interior.min.x() + 0.08, 1e-9);
}

TEST(DrawerPlacement, WhatFitsNeitherWayStillHasASpot) {
  // A hand half a metre wide fits nowhere: the object lies midway, within a millimetre.
  const auto p = drawer_placement(drawer(), shipped_scene().object("sponge"), hand(0.25, 0.25));
  for (int axis : {0, 1}) {
    EXPECT_GT(centre_max(p, axis), centre_min(p, axis)) << axis;
    EXPECT_LE(centre_max(p, axis) - centre_min(p, axis), 1e-3 + 1e-12) << axis;
  }
}

TEST(DrawerClearance, TheShippedDrawersWallsAndCounterTop) {
  // Its walls stand 2 cm outside the floor, and the counter top begins 4 cm before it.
  EXPECT_NEAR(drawer().clearance.wall_gap, 0.02, 1e-9);
  EXPECT_NEAR(drawer().clearance.covered, 0.04, 1e-9);
}

TEST(DrawerClearance, ADeeperCounterTopAndWiderWallsMoveTheStrip) {
  Drawer d = drawer();
  for (auto& s : d.shapes) {  // the side walls and the front panel a centimetre further out
    const Eigen::Vector3d at = s.origin.translation();
    if (at.z() <= d.interior.height) continue;
    if (at.x() < d.interior.min.x()) s.origin.translation().x() -= 0.01;
    if (at.x() > d.interior.max.x()) s.origin.translation().x() += 0.01;
    if (at.y() < d.interior.min.y()) s.origin.translation().y() -= 0.01;
  }
  auto furniture = shipped_scene().furniture();
  Furniture top{"top", {PlacedShape{Shape::box({0.5, 0.7, 0.04}), Eigen::Isometry3d::Identity()}}};
  top.shapes[0].origin.translation() = Eigen::Vector3d(1.6, 4.73, 0.95);  // its edge 6 cm before the floor
  furniture.push_back(top);
  d.clearance = drawer_clearance(d, furniture);
  EXPECT_NEAR(d.clearance.wall_gap, 0.03, 1e-9);
  EXPECT_NEAR(d.clearance.covered, 0.06, 1e-9);
  // The shipped hand now reaches 3 cm past the floor's front edge before the wall (it stops 1 cm
  // sooner), and the strip ends 2 cm sooner.
  const auto p = drawer_placement(d, shipped_scene().object("energy bar"), hand(0.07, 0.025));
  EXPECT_NEAR(centre_min(p, 1), d.interior.min.y() + 0.04, 1e-9);
  EXPECT_NEAR(centre_max(p, 1), d.interior.min.y() + 0.06, 1e-9);
}

TEST(DrawerClearance, AnUncoveredDrawerOpensItsWholeFloor) {
  Drawer d = drawer();
  d.clearance = drawer_clearance(d, {});
  EXPECT_EQ(d.clearance.covered, -std::numeric_limits<double>::infinity());
  // The hand then keeps from the back wall as it does from the front one.
  const auto p = drawer_placement(d, shipped_scene().object("apple"), hand(0.07, 0.025));
  const double keep = std::max(p.half.y(), 0.07 - 0.02);
  EXPECT_NEAR(centre_min(p, 1), d.interior.min.y() + keep, 1e-9);
  EXPECT_NEAR(centre_max(p, 1), d.interior.max.y() - keep, 1e-9);
}

}  // namespace
