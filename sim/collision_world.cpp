#include "sim/collision_world.hpp"

#include "sim/error.hpp"
#include "sim/shape_distance.hpp"

#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <limits>

namespace saycan::sim {

struct CollisionWorld::Tag {
  std::string name;
  const fcl::CollisionObjectd* hull = nullptr;  // of a link's mesh, posed with it
};

// A broadphase query object whose box is set directly rather than computed from a shape.
class CollisionWorld::AabbProbe : public fcl::CollisionObjectd {
 public:
  AabbProbe() : fcl::CollisionObjectd(std::make_shared<fcl::Sphered>(1e-3)) {}
  void set_aabb(const fcl::AABBd& box) { aabb = box; }
};

struct CollisionWorld::Obstacle {
  Tag tag;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::vector<PlacedShape> shapes;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;

  void place(const Eigen::Isometry3d& p) {
    pose = p;
    for (std::size_t i = 0; i < objects.size(); ++i) set_pose(*objects[i], pose * shapes[i].origin);
  }
};

namespace {

// FCL's AABB::overlap is an out-of-line call; this test runs for every pair on the hot path.
bool boxes_overlap(const fcl::AABBd& a, const fcl::AABBd& b) {
  return a.min_[0] <= b.max_[0] && b.min_[0] <= a.max_[0] && a.min_[1] <= b.max_[1] && b.min_[1] <= a.max_[1] &&
         a.min_[2] <= b.max_[2] && b.min_[2] <= a.max_[2];
}

// Whether the boxes that bound two objects in their own frames are apart (separating axes):
// far tighter than the world boxes about their bounding spheres, which a link's neighbours
// and the furniture it passes often meet, and a few dozen flops against a GJK or a BVH
// descent. False when a box is unbounded (a plane).
bool local_boxes_apart(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b) {
  const fcl::AABBd& la = a->collisionGeometry()->aabb_local;
  const fcl::AABBd& lb = b->collisionGeometry()->aabb_local;
  const Eigen::Vector3d ha = 0.5 * (la.max_ - la.min_), hb = 0.5 * (lb.max_ - lb.min_);
  if (!ha.allFinite() || !hb.allFinite()) return false;
  const fcl::Transform3d& ta = a->getTransform();
  const fcl::Transform3d& tb = b->getTransform();
  const Eigen::Matrix3d ra_t = ta.linear().transpose();
  const Eigen::Vector3d t = ra_t * (tb * lb.center() - ta * la.center());
  return fcl::obbDisjoint<double>(ra_t * tb.linear(), t, ha, hb);
}

}  // namespace

// What one pass over the world looks for, and what it found.
struct CollisionWorld::Query {
  bool want_distance = false;
  bool stop_at_first = true;
  bool hulls_first = false;  // test meshes' hulls before the meshes: the exact check
  CollisionReport contact;
  DistanceReport nearest{std::numeric_limits<double>::infinity(), "", ""};
  fcl::CollisionRequestd collision_request;
  fcl::DistanceRequestd distance_request;

  // Returns true when the pass may stop.
  bool test(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b) {
    if (want_distance) {
      const double d = shape_distance(a, b, distance_request);
      if (d < nearest.distance) nearest = {d, name(a), name(b)};
      return false;
    }
    if (!boxes_overlap(a->getAABB(), b->getAABB()) || local_boxes_apart(a, b)) return false;
    fcl::CollisionResultd result;
    if (hulls_first) {
      // A hull holds its mesh: hulls apart, meshes apart, and the BVHs need not be walked.
      const auto* ha = hull(a);
      const auto* hb = hull(b);
      if ((ha || hb) && fcl::collide(ha ? ha : a, hb ? hb : b, collision_request, result) == 0) return false;
      result.clear();
    }
    if (fcl::collide(a, b, collision_request, result) == 0) return false;
    if (!contact.collision) contact = {true, name(a), name(b)};
    return stop_at_first;
  }

  static std::string name(const fcl::CollisionObjectd* o) { return static_cast<const Tag*>(o->getUserData())->name; }
  static const fcl::CollisionObjectd* hull(const fcl::CollisionObjectd* o) {
    return static_cast<const Tag*>(o->getUserData())->hull;
  }
};

bool CollisionWorld::on_gather(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* nearby = static_cast<std::vector<fcl::CollisionObjectd*>*>(data);
  nearby->push_back(a->getUserData() == nullptr ? b : a);  // the probe carries no tag
  return false;
}

bool CollisionWorld::on_distance(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& distance) {
  auto* query = static_cast<Query*>(data);
  query->test(a, b);
  distance = query->nearest.distance;  // lets the tree prune what cannot be nearer
  return false;
}

CollisionWorld::CollisionWorld(std::shared_ptr<const RobotModel> robot,
                               std::shared_ptr<const SelfCollisionMatrix> self_collision)
    : robot_(std::move(robot)),
      self_collision_(std::move(self_collision)),
      bodies_(*robot_),
      environment_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()),
      probe_(std::make_unique<AabbProbe>()) {
  const auto& bodies = bodies_.bodies();
  const auto has_hull = [](const Link& link) {
    return std::any_of(link.collisions.begin(), link.collisions.end(),
                       [](const auto& c) { return c.shape.hull != nullptr; });
  };
  if (std::any_of(robot_->links().begin(), robot_->links().end(), has_hull))
    hull_bodies_.emplace(*robot_, Geometry::Hulls);
  body_groups_.resize(2);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    // Bodies fixed to the root (the base) and bodies behind a moving joint (the arm); the
    // held object joins the last group.
    bool moves = false;
    for (int l = bodies[i].link; l >= 0 && !moves;) {
      const int pj = robot_->links()[l].parent_joint;
      if (pj < 0) break;
      moves = robot_->joints()[pj].moves();
      l = robot_->joints()[pj].parent_link;
    }
    body_groups_[moves ? 1 : 0].push_back(static_cast<int>(i));
    body_tags_.push_back(
        std::make_unique<Tag>(Tag{"link " + robot_->links()[bodies[i].link].name, bodies[i].hull.get()}));
    bodies[i].object->setUserData(body_tags_.back().get());
    if (hull_bodies_) hull_bodies_->bodies()[i].object->setUserData(body_tags_.back().get());
    for (std::size_t k = i + 1; k < bodies.size(); ++k) {
      if (bodies[i].link != bodies[k].link && self_collision_->enabled(bodies[i].link, bodies[k].link)) {
        self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(k));
      }
    }
  }
  environment_->setup();
}

CollisionWorld::CollisionWorld(const CollisionWorld& other)
    : robot_(other.robot_),
      self_collision_(other.self_collision_),
      bodies_(other.bodies_),
      hull_bodies_(other.hull_bodies_),
      self_pairs_(other.self_pairs_),
      body_groups_(other.body_groups_),
      environment_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()),
      probe_(std::make_unique<AabbProbe>()),
      held_name_(other.held_name_),
      held_link_(other.held_link_),
      held_offset_(other.held_offset_),
      held_may_touch_(other.held_may_touch_) {
  for (std::size_t i = 0; i < bodies_.bodies().size(); ++i) {
    body_tags_.push_back(std::make_unique<Tag>(Tag{other.body_tags_[i]->name, bodies_.bodies()[i].hull.get()}));
    bodies_.bodies()[i].object->setUserData(body_tags_.back().get());
    if (hull_bodies_) hull_bodies_->bodies()[i].object->setUserData(body_tags_.back().get());
  }
  auto copy = [](const Obstacle& from) {
    auto o = std::make_unique<Obstacle>();
    o->tag = from.tag;
    o->shapes = from.shapes;
    for (const auto& s : o->shapes) o->objects.push_back(std::make_unique<fcl::CollisionObjectd>(s.shape.geometry));
    for (auto& obj : o->objects) obj->setUserData(&o->tag);
    o->place(from.pose);
    return o;
  };
  for (const auto& [name, o] : other.obstacles_) {
    auto& mine = obstacles_[name] = copy(*o);
    for (auto& obj : mine->objects) environment_->registerObject(obj.get());
  }
  if (other.held_) held_ = copy(*other.held_);
  environment_->setup();
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::add_obstacle(const std::string& name, const std::vector<PlacedShape>& shapes,
                                  const Eigen::Isometry3d& pose) {
  if (has_obstacle(name) || held_name_ == name)
    throw SimError("the collision world already has an obstacle named '" + name + "'");
  if (shapes.empty()) throw SimError("obstacle '" + name + "' has no shapes");
  for (const auto& s : shapes) {
    if (!s.shape.geometry)
      throw SimError("obstacle '" + name + "' has a shape without geometry (build it with Shape::box and the like)");
  }
  auto o = std::make_unique<Obstacle>();
  o->tag.name = name;
  o->shapes = shapes;
  for (const auto& s : shapes) {
    o->objects.push_back(std::make_unique<fcl::CollisionObjectd>(s.shape.geometry));
    o->objects.back()->setUserData(&o->tag);
  }
  o->place(pose);
  // Inserted with their bounding boxes as placed: refitting the whole tree after each one, as
  // update() does, made a scene of n objects take n^2.
  for (auto& obj : o->objects) environment_->registerObject(obj.get());
  obstacles_[name] = std::move(o);
}

void CollisionWorld::set_obstacle_pose(const std::string& name, const Eigen::Isometry3d& pose) {
  auto it = obstacles_.find(name);
  if (it == obstacles_.end()) throw SimError("the collision world has no obstacle named '" + name + "'");
  it->second->place(pose);
  for (auto& obj : it->second->objects) environment_->update(obj.get());
}

void CollisionWorld::remove_obstacle(const std::string& name) {
  auto it = obstacles_.find(name);
  if (it == obstacles_.end()) throw SimError("the collision world has no obstacle named '" + name + "'");
  for (auto& obj : it->second->objects) environment_->unregisterObject(obj.get());
  obstacles_.erase(it);
}

bool CollisionWorld::has_obstacle(const std::string& name) const { return obstacles_.count(name) != 0; }

Eigen::Isometry3d CollisionWorld::obstacle_pose(const std::string& name) const {
  auto it = obstacles_.find(name);
  if (it == obstacles_.end()) throw SimError("the collision world has no obstacle named '" + name + "'");
  return it->second->pose;
}

std::vector<std::string> CollisionWorld::obstacle_names() const {
  std::vector<std::string> names;
  for (const auto& [name, o] : obstacles_) names.push_back(name);
  return names;
}

void CollisionWorld::pose(const RobotState& state) { posed(state, Geometry::Exact); }

// Only the bodies a query checks are posed: the others keep the pose of their last query.
RobotBodies& CollisionWorld::posed(const RobotState& state, Geometry geometry) {
  RobotBodies& bodies = geometry == Geometry::Hulls && hull_bodies_ ? *hull_bodies_ : bodies_;
  robot_->link_transforms(state.q, link_poses_);
  const Eigen::Isometry3d root = state.base.isometry();
  bodies.update(root, link_poses_);
  world_link_poses_.resize(link_poses_.size());
  for (std::size_t i = 0; i < link_poses_.size(); ++i) world_link_poses_[i] = root * link_poses_[i];
  if (held_) held_->place(world_link_poses_[held_link_] * held_offset_);
  return bodies;
}

void CollisionWorld::set_planning_geometry(const std::string& link,
                                           const std::shared_ptr<fcl::CollisionGeometryd>& geometry) {
  const int l = robot_->link_index(link);
  if (!geometry) throw SimError("no planning geometry given for link '" + link + "'");
  if (!hull_bodies_) hull_bodies_.emplace(bodies_);
  bool found = false;
  for (auto& body : hull_bodies_->bodies()) {
    if (body.link != l) continue;
    void* tag = body.object->getUserData();
    body.object = std::make_unique<fcl::CollisionObjectd>(geometry);
    body.object->setUserData(tag);
    found = true;
  }
  if (!found) throw SimError("link '" + link + "' has no collision geometry to stand in for");
}

void CollisionWorld::attach(const std::string& name, const std::string& link, const RobotState& state) {
  if (held_) throw SimError("cannot attach '" + name + "': the gripper already holds '" + *held_name_ + "'");
  auto it = obstacles_.find(name);
  if (it == obstacles_.end()) throw SimError("cannot attach '" + name + "': no such obstacle");
  const int l = robot_->link_index(link);
  pose(state);
  for (auto& obj : it->second->objects) environment_->unregisterObject(obj.get());
  held_ = std::move(it->second);
  obstacles_.erase(it);
  held_name_ = name;
  held_->tag.name = "held " + name;
  held_link_ = l;
  held_offset_ = world_link_poses_[l].inverse() * held_->pose;
  held_may_touch_.assign(bodies_.bodies().size(), 0);
  for (std::size_t b = 0; b < bodies_.bodies().size(); ++b) {
    held_may_touch_[b] = robot_->is_ancestor(l, bodies_.bodies()[b].link) ? 1 : 0;
  }
}

std::optional<std::string> CollisionWorld::detach(const RobotState& state) {
  if (!held_) return std::nullopt;
  pose(state);
  auto name = *held_name_;
  held_->tag.name = name;
  for (auto& obj : held_->objects) environment_->registerObject(obj.get());
  environment_->update();
  obstacles_[name] = std::move(held_);
  held_name_.reset();
  held_link_ = -1;
  return name;
}

Eigen::Isometry3d CollisionWorld::held_pose(const RobotState& state) {
  if (!held_) throw SimError("the gripper holds nothing");
  pose(state);
  return held_->pose;
}

double CollisionWorld::held_reach(int link, const RobotState& state) {
  if (!held_) return 0.0;
  pose(state);
  const Eigen::Vector3d origin = world_link_poses_[link].translation();
  double reach = 0.0;
  for (const auto& s : held_->shapes) {
    reach = std::max(reach, ((held_->pose * s.origin).translation() - origin).norm() + s.shape.bounding_radius);
  }
  return reach;
}

bool CollisionWorld::held_touches(const std::vector<int>& links, const RobotState& state) {
  if (!held_) return false;
  pose(state);
  Query query;
  query.hulls_first = true;
  for (const auto& body : bodies_.bodies()) {
    if (std::find(links.begin(), links.end(), body.link) == links.end()) continue;
    for (const auto& obj : held_->objects) {
      if (query.test(obj.get(), body.object.get())) return true;
    }
  }
  return false;
}

void CollisionWorld::run(const RobotState& state, Query& query, Geometry geometry) {
  auto& bodies = posed(state, geometry).bodies();
  if (query.want_distance) {
    // Distance needs every pair, so the broadphase only enumerates them.
    for (auto& b : bodies) environment_->distance(b.object.get(), &query, on_distance);
    if (held_) {
      for (auto& obj : held_->objects) environment_->distance(obj.get(), &query, on_distance);
    }
  } else {
    // One broadphase query per group of bodies instead of one per body: the environment
    // objects whose boxes meet the box around the group, which each of its bodies then tests.
    // The base's group and the arm's are apart, so that the arm over a counter does not make
    // the base test the counter's top, nor the base the arm the counter's plinth.
    for (std::size_t g = 0; g < body_groups_.size(); ++g) {
      const bool with_held = held_ && g + 1 == body_groups_.size();
      fcl::AABBd around;  // starts empty: a group may have no collision geometry at all
      for (int b : body_groups_[g]) around += bodies[b].object->getAABB();
      if (with_held) {
        for (const auto& obj : held_->objects) around += obj->getAABB();
      }
      probe_->set_aabb(around);
      nearby_.clear();
      environment_->collide(probe_.get(), &nearby_, on_gather);
      for (auto* other : nearby_) {
        for (int b : body_groups_[g]) {
          if (query.test(bodies[b].object.get(), other)) return;
        }
        if (with_held) {
          for (auto& obj : held_->objects) {
            if (query.test(obj.get(), other)) return;
          }
        }
      }
    }
  }
  for (auto [i, k] : self_pairs_) {
    if (query.test(bodies[i].object.get(), bodies[k].object.get())) return;
  }
  if (!held_) return;
  for (auto& obj : held_->objects) {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (!held_may_touch_[b] && query.test(obj.get(), bodies[b].object.get())) return;
    }
  }
}

bool CollisionWorld::in_collision(const RobotState& state, Geometry geometry) {
  Query query;
  query.hulls_first = geometry == Geometry::Exact;
  run(state, query, geometry);
  return query.contact.collision;
}

CollisionReport CollisionWorld::check(const RobotState& state, Geometry geometry) {
  Query query;
  query.hulls_first = geometry == Geometry::Exact;
  run(state, query, geometry);
  return query.contact;
}

DistanceReport CollisionWorld::min_distance(const RobotState& state) {
  Query query;
  query.want_distance = true;
  run(state, query);
  return query.nearest;
}

}  // namespace saycan::sim
