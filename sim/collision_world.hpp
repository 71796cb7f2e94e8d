// The FCL collision world around one robot: its links (self-collision filtered by the
// robot's SelfCollisionMatrix), named obstacles (furniture that stays, objects that move) in
// a dynamic AABB tree, and at most one object held in the gripper, which moves with its link
// and collides with everything but the gripper. Queries take a full robot state.
//
// A query checks the links' exact shapes, or, for the planning loop, each mesh's convex hull
// in its place (Geometry::Hulls): a hull holds its mesh, so a state free for the hulls is free
// for the meshes, and a convex pair is tested by GJK/MPR instead of a BVH descent. Primitive
// shapes are the same either way, and so are obstacles and the held object.
//
// A world is not thread-safe (queries pose its objects); copy it to give each thread its own.
#pragma once

#include "sim/robot_bodies.hpp"
#include "sim/robot_model.hpp"
#include "sim/robot_state.hpp"
#include "sim/self_collision_matrix.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace saycan::sim {

struct CollisionReport {
  bool collision = false;
  std::string first;  // "link upper_arm_link", "table", "held apple"
  std::string second;
};

struct DistanceReport {
  double distance = 0.0;  // negative or zero when in collision
  std::string first;
  std::string second;
};

class CollisionWorld {
 public:
  CollisionWorld(std::shared_ptr<const RobotModel> robot, std::shared_ptr<const SelfCollisionMatrix> self_collision);
  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld&) = delete;
  ~CollisionWorld();

  using Geometry = RobotBodies::Geometry;

  const RobotModel& robot() const { return *robot_; }
  std::shared_ptr<const RobotModel> robot_ptr() const { return robot_; }

  // An obstacle is a named group of shapes placed relative to the group's pose. Names are
  // unique; adding one that exists throws SimError.
  void add_obstacle(const std::string& name, const std::vector<PlacedShape>& shapes, const Eigen::Isometry3d& pose);
  void set_obstacle_pose(const std::string& name, const Eigen::Isometry3d& pose);
  void remove_obstacle(const std::string& name);
  bool has_obstacle(const std::string& name) const;
  Eigen::Isometry3d obstacle_pose(const std::string& name) const;
  std::vector<std::string> obstacle_names() const;

  // Takes obstacle `name` out of the environment and fixes it to `link` where it is now
  // relative to that link in `state`. The link and its descendants (the fingers) may touch it.
  void attach(const std::string& name, const std::string& link, const RobotState& state);
  // Puts the held object back into the environment where `state` leaves it; returns its name.
  std::optional<std::string> detach(const RobotState& state);
  const std::optional<std::string>& held() const { return held_name_; }
  // Where the held object is in the world at `state`.
  Eigen::Isometry3d held_pose(const RobotState& state);
  // How far the held object's geometry reaches from `link`'s origin at `state`; 0 if none.
  double held_reach(int link, const RobotState& state);
  // Whether the held object meets a body of one of `links` at `state`, though that contact
  // is allowed: how far the fingers may close on it. False when nothing is held.
  bool held_touches(const std::vector<int>& links, const RobotState& state);

  // The hot path of planning: true at the first contact found.
  bool in_collision(const RobotState& state, Geometry geometry = Geometry::Exact);
  // The same check, naming the first pair found in contact.
  CollisionReport check(const RobotState& state, Geometry geometry = Geometry::Exact);
  // Whether Geometry::Hulls checks anything else than Geometry::Exact: some link has a mesh.
  bool has_hulls() const { return hull_bodies_.has_value(); }
  // Puts `geometry` in the place of the hulls of `link`'s bodies: an approximation of a
  // caller's own, which the planner trusts no more than a hull (its paths are checked on the
  // exact shapes before they are returned).
  void set_planning_geometry(const std::string& link, const std::shared_ptr<fcl::CollisionGeometryd>& geometry);

  // The smallest distance between any two bodies that are checked, and which they are.
  DistanceReport min_distance(const RobotState& state);

  // Link poses in the world after the last query or pose().
  const std::vector<Eigen::Isometry3d>& link_poses_world() const { return world_link_poses_; }
  void pose(const RobotState& state);

 private:
  struct Tag;
  struct Obstacle;
  struct HeldBody;
  struct Query;
  class AabbProbe;

  void run(const RobotState& state, Query& query, Geometry geometry = Geometry::Exact);
  RobotBodies& posed(const RobotState& state, Geometry geometry);
  static bool on_gather(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data);
  static bool on_distance(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& distance);
  void register_obstacle(Obstacle& o);

  std::shared_ptr<const RobotModel> robot_;
  std::shared_ptr<const SelfCollisionMatrix> self_collision_;
  RobotBodies bodies_;
  std::optional<RobotBodies> hull_bodies_;  // indexed as bodies_; only when they differ
  std::vector<std::unique_ptr<Tag>> body_tags_;
  std::vector<std::pair<int, int>> self_pairs_;  // body indices to check against each other
  std::vector<std::vector<int>> body_groups_;    // bodies queried together against the environment
  std::map<std::string, std::unique_ptr<Obstacle>> obstacles_;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> environment_;
  std::unique_ptr<AabbProbe> probe_;
  std::vector<fcl::CollisionObjectd*> nearby_;  // scratch of run()
  std::unique_ptr<Obstacle> held_;
  std::optional<std::string> held_name_;
  int held_link_ = -1;
  Eigen::Isometry3d held_offset_ = Eigen::Isometry3d::Identity();
  std::vector<char> held_may_touch_;  // per body
  std::vector<Eigen::Isometry3d> link_poses_;
  std::vector<Eigen::Isometry3d> world_link_poses_;
};

}  // namespace saycan::sim
