// Where things lie in the drawer for hands of each width: the shipped hand takes boxes laid
// across the pull axis, as the kitchen always laid them; a hand too wide to fit between the
// front wall and the counter top that way takes them laid along it.
#include "sim/drawer_placement.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
