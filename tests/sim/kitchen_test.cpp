// The kitchen's state: the symbolic view derived from geometry, seeded randomisation that
// yields valid and varied states, the drawer's slide carrying its contents, and noise.
#include "sim/kitchen.hpp"
#include "sim/error.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace saycan::sim;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

class KitchenTest : public ::testing::Test {};

TEST_F(KitchenTest, DefaultSymbolicStateIsTheScenesPlacement) {
  Kitchen k(shipped_robot(), shipped_scene());
  const auto s = k.symbolic();
  EXPECT_EQ(s.robot_at, "close counter");
  EXPECT_FALSE(s.holding);
  EXPECT_EQ(s.drawers_open.at("drawer"), false);
  ASSERT_EQ(s.objects.size(), 15u);
  for (const auto& o : shipped_scene().objects()) EXPECT_EQ(s.objects.at(o.name), o.place) << o.name;
}

TEST_F(KitchenTest, RandomisationIsSeeded) {
  Kitchen a(shipped_robot(), shipped_scene(), 5), b(shipped_robot(), shipped_scene(), 5),
      c(shipped_robot(), shipped_scene(), 6);
  a.randomize();
  b.randomize();
  c.randomize();
  EXPECT_EQ(a.symbolic(), b.symbolic());
  EXPECT_EQ(a.sim().state().base.x, b.sim().state().base.x);
  for (const auto& o : shipped_scene().objects()) {
    if (a.world().has_obstacle(o.name)) {
      EXPECT_TRUE(a.object_pose(o.name).isApprox(b.object_pose(o.name))) << o.name;
    }
  }
  bool differs = !(a.symbolic() == c.symbolic());
  for (const auto& o : shipped_scene().objects()) {
    if (a.world().has_obstacle(o.name) && c.world().has_obstacle(o.name))
      differs = differs || !a.object_pose(o.name).isApprox(c.object_pose(o.name));
  }
  EXPECT_TRUE(differs);
}

TEST_F(KitchenTest, RandomStatesAreValidAndVaried) {
  std::set<std::string> places, robot_places;
  int holding = 0, drawer_open = 0, near_back_edge = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Kitchen k(shipped_robot(), shipped_scene(), seed);
    k.randomize();
    ASSERT_FALSE(k.world().in_collision(k.sim().state()))
        << "seed " << seed << ": " << k.world().check(k.sim().state()).first;
    const auto s = k.symbolic();
    ASSERT_TRUE(s.robot_at) << "seed " << seed;
    robot_places.insert(*s.robot_at);
    holding += s.holding ? 1 : 0;
    drawer_open += s.drawers_open.at("drawer") ? 1 : 0;
    for (const auto& [name, place] : s.objects) {
      places.insert(place);
      ASSERT_NE(place, "floor") << "seed " << seed << ": " << name;
      if (place == "close counter" || place == "far counter") {
        near_back_edge += k.object_pose(name).translation().y() > 4.8 ? 1 : 0;
      }
    }
    // No two objects in the world touch.
    for (const auto& a : shipped_scene().objects()) {
      if (!k.world().has_obstacle(a.name)) continue;
      CollisionWorld probe(k.world());
      const auto pose = probe.obstacle_pose(a.name);
      probe.remove_obstacle(a.name);
      for (const auto& b : shipped_scene().objects()) {
        if (b.name == a.name || !probe.has_obstacle(b.name)) continue;
        const double gap = (probe.obstacle_pose(b.name).translation() - pose.translation()).head<2>().norm();
        EXPECT_GT(gap, 0.02) << "seed " << seed << ": " << a.name << " on " << b.name;
      }
    }
  }
  EXPECT_EQ(robot_places.size(), shipped_scene().locations().size());
  for (const char* p : {"close counter", "far counter", "table", "drawer", "user", "trash can", "gripper"})
    EXPECT_TRUE(places.count(p)) << p;
  EXPECT_GT(holding, 20);
  EXPECT_GT(drawer_open, 40);
  EXPECT_GT(near_back_edge, 20);
}

TEST_F(KitchenTest, DrawerCarriesWhatLiesInIt) {
  Kitchen k(shipped_robot(), shipped_scene());
  const auto& d = shipped_scene().drawers().front();
  Eigen::Isometry3d inside = Eigen::Isometry3d::Identity();
  const auto& sponge = shipped_scene().object("sponge");
  inside.translation() = Eigen::Vector3d(1.6, 4.6, d.interior.height + 0.5 * sponge.height() + 1e-3);
  k.world().set_obstacle_pose("sponge", inside);
  EXPECT_EQ(k.place_of("sponge"), "drawer");
  k.set_drawer_opening("drawer", d.travel);
  EXPECT_TRUE(k.drawer_open("drawer"));
  EXPECT_EQ(k.place_of("sponge"), "drawer");
  EXPECT_NEAR(k.object_pose("sponge").translation().y(), 4.6 - d.travel, 1e-9);
  EXPECT_TRUE(k.world().obstacle_pose("drawer").translation().isApprox(d.axis * d.travel));
}

TEST_F(KitchenTest, NoisePerturbsTheBaseButNeverIntoContact) {
  Kitchen k(shipped_robot(), shipped_scene(), 3);
  const auto before = k.sim().state().base;
  k.perturb_base();
  EXPECT_EQ(k.sim().state().base.x, before.x) << "noise is off by default";
  k.noise.enabled = true;
  double moved = 0.0;
  for (int i = 0; i < 50; ++i) {
    k.perturb_base();
    ASSERT_FALSE(k.world().in_collision(k.sim().state()));
    moved = std::max(moved, std::hypot(k.sim().state().base.x - before.x, k.sim().state().base.y - before.y));
  }
  EXPECT_GT(moved, 0.005);
}

TEST_F(KitchenTest, ObjectsSentAwayLeaveTheWorld) {
  Kitchen k(shipped_robot(), shipped_scene());
  k.send_away("apple", "user");
  EXPECT_FALSE(k.world().has_obstacle("apple"));
  EXPECT_EQ(k.symbolic().objects.at("apple"), "user");
  EXPECT_THROW(k.object_pose("apple"), SimError);
}

}  // namespace

namespace {

TEST_F(KitchenTest, PlacesObjectsWhereTheyAreAsked) {
  Kitchen k(shipped_robot(), shipped_scene(), 4);
  k.place("apple", "far counter");
  k.place("lime", "drawer");
  k.place("coke can", "trash can");
  k.place("coke can", "table");  // back into the world from the trash can
  k.place("orange", "user");
  const auto s = k.symbolic();
  EXPECT_EQ(s.objects.at("apple"), "far counter");
  EXPECT_EQ(s.objects.at("lime"), "drawer");
  EXPECT_EQ(s.objects.at("coke can"), "table");
  EXPECT_EQ(s.objects.at("orange"), "user");
  EXPECT_FALSE(k.world().has_obstacle("orange"));
  // Within easy reach of where the robot stands at the table, not at its far edge.
  const auto& table = shipped_scene().location("table");
  const Eigen::Vector2d at = k.object_pose("coke can").translation().head<2>();
  const BasePose base = shipped_scene().approach_pose(table, at);
  EXPECT_LE((at - Eigen::Vector2d(base.x, base.y)).norm(), 0.65);
  EXPECT_THROW(k.place("apple", "sink"), SimError);
}

TEST_F(KitchenTest, StandsAndHolds) {
  Kitchen k(shipped_robot(), shipped_scene());
  k.stand_at("table");
  EXPECT_EQ(k.robot_location(), "table");
  EXPECT_TRUE(k.hold("lime"));
  EXPECT_FALSE(k.world().in_collision(k.sim().state()));
  EXPECT_FALSE(k.hold("orange")) << "the gripper is full";
  const auto s = k.symbolic();
  EXPECT_EQ(s.holding, "lime");
  EXPECT_EQ(s.objects.at("lime"), "gripper");
  EXPECT_THROW(k.place("lime", "table"), SimError);
  Kitchen empty(shipped_robot(), shipped_scene());
  empty.send_away("apple", "trash can");
  EXPECT_FALSE(empty.hold("apple")) << "not in the world";
}

}  // namespace
