#include "sim/kitchen.hpp"

#include "sim/drawer_placement.hpp"
#include "sim/error.hpp"
#include "sim/grasp_pose.hpp"
#include "sim/motion_bound.hpp"

#include <cmath>
#include <numbers>

namespace saycan::sim {
namespace {

constexpr double kAtLocationDistance = 0.45;  // m from a location's working line
constexpr double kAtLocationHeading = 0.6;    // rad from its heading
constexpr double kOnSurfaceTolerance = 0.03;  // m between an object's bottom and a surface
constexpr double kEasyReach = 0.65;           // m ahead of the base; the scene's objects lie 0.5-0.6 m ahead

double footprint_radius(const SceneObject& o) {
  const auto& d = o.shape.dimensions;
  switch (o.shape.kind) {
    case Shape::Kind::Box: return 0.5 * std::hypot(d.x(), d.y());
    case Shape::Kind::Cylinder:
    case Shape::Kind::Sphere: return d.x();
    case Shape::Kind::Mesh: break;
  }
  return o.shape.bounding_radius;
}

}  // namespace

Kitchen::Kitchen(const Robot& robot, const Scene& scene, std::uint64_t seed) : sim_(robot, scene), rng_(seed) {
  for (const auto& d : scene.drawers()) drawer_openings_[d.name] = 0.0;
}

std::optional<std::string> Kitchen::robot_location() {
  const BasePose b = sim_.state().base;
  const Eigen::Vector2d here(b.x, b.y);
  std::optional<std::string> best;
  double best_distance = kAtLocationDistance;
  auto consider = [&](const std::string& name, const BasePose& p) {
    const double d = (Eigen::Vector2d(p.x, p.y) - here).norm();
    if (d <= best_distance && std::abs(angle_difference(p.theta, b.theta)) <= kAtLocationHeading) {
      best_distance = d;
      best = name;
    }
  };
  for (const auto& loc : scene().locations()) consider(loc.name, scene().approach_pose(loc, here));
  for (const auto& d : scene().drawers()) consider(d.location, d.approach);
  return best;
}

Eigen::Isometry3d Kitchen::object_pose(const std::string& object) {
  if (world().held() == object) return world().held_pose(sim_.state());
  if (!world().has_obstacle(object))
    throw SimError("the " + object + " is not in the world (it is at the " + place_of(object) + ")");
  return world().obstacle_pose(object);
}

std::string Kitchen::place_of(const std::string& object) {
  if (auto it = away_.find(object); it != away_.end()) return it->second;
  if (world().held() == object) return "gripper";
  const auto& o = scene().object(object);
  const Eigen::Vector3d p = world().obstacle_pose(object).translation();
  const double bottom = p.z() - 0.5 * o.height();
  for (const auto& d : scene().drawers()) {
    const Eigen::Vector3d slide = d.axis * drawer_opening(d.name);
    Surface floor = d.interior;
    floor.min += slide.head<2>();
    floor.max += slide.head<2>();
    if (floor.contains(p.head<2>()) && std::abs(bottom - (d.interior.height + slide.z())) < kOnSurfaceTolerance)
      return d.name;
  }
  for (const auto& loc : scene().locations()) {
    if (loc.surface && loc.surface->contains(p.head<2>()) &&
        std::abs(bottom - loc.surface->height) < kOnSurfaceTolerance)
      return loc.name;
  }
  return "floor";
}

SymbolicState Kitchen::symbolic() {
  SymbolicState s;
  s.robot_at = robot_location();
  s.holding = world().held();
  for (const auto& o : scene().objects()) s.objects[o.name] = place_of(o.name);
  for (const auto& d : scene().drawers()) s.drawers_open[d.name] = drawer_open(d.name);
  return s;
}

double Kitchen::drawer_opening(const std::string& drawer) const {
  auto it = drawer_openings_.find(drawer);
  if (it == drawer_openings_.end()) throw SimError("the scene has no drawer '" + drawer + "'");
  return it->second;
}

bool Kitchen::drawer_open(const std::string& drawer) const {
  for (const auto& d : scene().drawers()) {
    if (d.name == drawer) return drawer_opening(drawer) > 0.5 * d.travel;
  }
  throw SimError("the scene has no drawer '" + drawer + "'");
}

const Drawer* Kitchen::drawer_at(const std::string& location) const {
  for (const auto& d : scene().drawers()) {
    if (d.location == location) return &d;
  }
  return nullptr;
}

void Kitchen::set_drawer_opening(const std::string& drawer, double opening) {
  const Drawer* d = nullptr;
  for (const auto& candidate : scene().drawers()) d = candidate.name == drawer ? &candidate : d;
  if (d == nullptr) throw SimError("the scene has no drawer '" + drawer + "'");
  opening = std::clamp(opening, 0.0, d->travel);
  std::vector<std::string> inside;
  for (const auto& o : scene().objects()) {
    if (world().has_obstacle(o.name) && place_of(o.name) == drawer) inside.push_back(o.name);
  }
  const Eigen::Vector3d shift = d->axis * (opening - drawer_openings_[drawer]);
  drawer_openings_[drawer] = opening;
  if (world().held() != drawer) world().set_obstacle_pose(drawer, d->pose(opening));
  for (const auto& name : inside) {
    world().set_obstacle_pose(name, Eigen::Translation3d(shift) * world().obstacle_pose(name));
  }
}

MotionReport Kitchen::slide_drawer(const std::string& drawer, double opening) {
  const Drawer* d = nullptr;
  for (const auto& candidate : scene().drawers()) d = candidate.name == drawer ? &candidate : d;
  if (d == nullptr) throw SimError("the scene has no drawer '" + drawer + "'");
  opening = std::clamp(opening, 0.0, d->travel);
  const double before = drawer_opening(drawer);

  // What lies in the drawer rides along; it leaves the world for the motion so that the
  // drawer, held like an object, does not collide with its own contents.
  std::vector<std::pair<std::string, Eigen::Isometry3d>> contents;
  for (const auto& o : scene().objects()) {
    if (world().has_obstacle(o.name) && place_of(o.name) == drawer)
      contents.emplace_back(o.name, world().obstacle_pose(o.name));
  }
  for (const auto& [name, pose] : contents) world().remove_obstacle(name);

  sim_.grasp(drawer);
  const Eigen::Isometry3d tool = Eigen::Translation3d(d->axis * (opening - before)) * sim_.tip_pose();
  MotionReport report = sim_.move_arm_straight(tool);
  sim_.release();
  const double after = report.ok ? opening : before;
  drawer_openings_[drawer] = after;
  world().set_obstacle_pose(drawer, d->pose(after));
  const Eigen::Translation3d shift(d->axis * (after - before));
  for (const auto& [name, pose] : contents) {
    world().add_obstacle(name, {PlacedShape{scene().object(name).shape, Eigen::Isometry3d::Identity()}}, shift * pose);
  }
  return report;
}

void Kitchen::settle(const std::string& object) {
  const auto& o = scene().object(object);
  Eigen::Isometry3d pose = world().obstacle_pose(object);
  const Eigen::Vector2d xy = pose.translation().head<2>();
  const double bottom = pose.translation().z() - 0.5 * o.height();
  // The highest floor under the object that is not above it.
  double floor = 0.0;
  auto consider = [&](const Surface& s, double lift) {
    if (s.contains(xy) && s.height + lift <= bottom + kOnSurfaceTolerance) floor = std::max(floor, s.height + lift);
  };
  for (const auto& loc : scene().locations()) {
    if (loc.surface) consider(*loc.surface, 0.0);
  }
  for (const auto& d : scene().drawers()) {
    const Eigen::Vector3d slide = d.axis * drawer_opening(d.name);
    Surface s = d.interior;
    s.min += slide.head<2>();
    s.max += slide.head<2>();
    consider(s, slide.z());
  }
  const Eigen::Vector3d x = pose.linear().col(0);
  pose.linear() = Eigen::AngleAxisd(std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation().z() = floor + 0.5 * o.height() + 1e-3;
  world().set_obstacle_pose(object, pose);
}

void Kitchen::send_away(const std::string& object, const std::string& place) {
  if (world().held() == object) throw SimError("the " + object + " is still in the gripper");
  if (world().has_obstacle(object)) world().remove_obstacle(object);
  away_[object] = place;
}

void Kitchen::perturb_base() {
  if (!noise.enabled) return;
  RobotState s = sim_.state();
  std::normal_distribution<double> position(0.0, noise.base_position_sigma), heading(0.0, noise.base_heading_sigma);
  s.base.x += position(rng_);
  s.base.y += position(rng_);
  s.base.theta = std::remainder(s.base.theta + heading(rng_), 2.0 * std::numbers::pi);
  if (!world().in_collision(s)) sim_.set_state(s);
}

bool Kitchen::place_object(const SceneObject& object, const std::string& place, bool within_easy_reach) {
  // Candidate spots over the whole surface, including its back edge; one time in three next
  // to an object already there, so that clutter is common.
  const Surface* surface = nullptr;
  const Location* location = nullptr;
  double lift = 0.0;
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  for (const auto& loc : scene().locations()) {
    if (loc.name == place && loc.surface) {
      surface = &*loc.surface;
      location = &loc;
    }
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool box = object.shape.kind == Shape::Kind::Box;
  const double r = footprint_radius(object);
  // On a surface a box stands at any heading, and only its footprint's circle is known clear.
  double heading = 2.0 * std::numbers::pi * unit(rng_);
  Eigen::Vector2d half = Eigen::Vector2d::Constant(r);
  DrawerPlacement in_drawer;
  for (const auto& d : scene().drawers()) {
    if (d.name != place) continue;
    in_drawer = drawer_placement(d, object, robot().gripper);
    if (box) heading = in_drawer.heading;
    half = in_drawer.half;
    surface = &in_drawer.floor;
    const Eigen::Vector3d slide = d.axis * drawer_opening(d.name);
    shift = slide.head<2>();
    lift = slide.z();
  }
  if (surface == nullptr) return false;
  std::vector<std::string> neighbours;
  for (const auto& o : scene().objects()) {
    if (o.name != object.name && world().has_obstacle(o.name) && place_of(o.name) == place)
      neighbours.push_back(o.name);
  }
  for (int attempt = 0; attempt < 40; ++attempt) {
    Eigen::Vector2d xy;
    if (!neighbours.empty() && unit(rng_) < 1.0 / 3.0) {
      const auto& n = neighbours[std::uniform_int_distribution<std::size_t>(0, neighbours.size() - 1)(rng_)];
      const double angle = 2.0 * std::numbers::pi * unit(rng_);
      xy = world().obstacle_pose(n).translation().head<2>() +
           (r + footprint_radius(scene().object(n)) + 0.01 + 0.04 * unit(rng_)) *
               Eigen::Vector2d(std::cos(angle), std::sin(angle));
    } else {
      xy = Eigen::Vector2d(
               surface->min.x() + half.x() + (surface->max.x() - surface->min.x() - 2 * half.x()) * unit(rng_),
               surface->min.y() + half.y() + (surface->max.y() - surface->min.y() - 2 * half.y()) * unit(rng_)) +
           shift;
    }
    Surface shifted = *surface;
    shifted.min += shift + half;
    shifted.max += shift - half;
    if (!shifted.contains(xy)) continue;
    if (within_easy_reach && location) {
      const BasePose base = scene().approach_pose(*location, xy);
      if ((xy - Eigen::Vector2d(base.x, base.y)).norm() > kEasyReach) continue;
    }
    bool free = true;
    for (const auto& n : neighbours) {
      const double gap =
          (world().obstacle_pose(n).translation().head<2>() - xy).norm() - r - footprint_radius(scene().object(n));
      free = free && gap > 0.005;
    }
    if (!free) continue;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), surface->height + lift + 0.5 * object.height() + 1e-3);
    if (box) pose.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    world().set_obstacle_pose(object.name, pose);
    return true;
  }
  return false;
}

void Kitchen::randomize() {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& d : scene().drawers()) set_drawer_opening(d.name, unit(rng_) < 0.35 ? d.travel : 0.0);

  std::vector<std::string> surfaces;
  for (const auto& loc : scene().locations()) {
    if (loc.surface) surfaces.push_back(loc.name);
  }
  for (const auto& o : scene().objects()) {
    const double u = unit(rng_);
    std::string place;
    if (u < 0.05) {
      send_away(o.name, "user");
      continue;
    }
    if (u < 0.10) {
      send_away(o.name, "trash can");
      continue;
    }
    if (u < 0.18 && !scene().drawers().empty()) place = scene().drawers().front().name;
    else place = surfaces[std::uniform_int_distribution<std::size_t>(0, surfaces.size() - 1)(rng_)];
    if (!place_object(o, place)) place_object(o, o.place);
  }

  // The robot at a random location, anywhere along its working line; half the time in front
  // of an object there, as a search for it would leave it.
  const auto& locations = scene().locations();
  for (int attempt = 0; attempt < 20; ++attempt) {
    const auto& loc = locations[std::uniform_int_distribution<std::size_t>(0, locations.size() - 1)(rng_)];
    RobotState s = sim_.state();
    s.base = loc.nav;
    if (loc.surface) {
      Eigen::Vector2d xy(loc.surface->min.x() + (loc.surface->max.x() - loc.surface->min.x()) * unit(rng_),
                         loc.surface->min.y() + (loc.surface->max.y() - loc.surface->min.y()) * unit(rng_));
      std::vector<Eigen::Vector2d> there;
      for (const auto& o : scene().objects()) {
        if (world().has_obstacle(o.name) && place_of(o.name) == loc.name)
          there.push_back(world().obstacle_pose(o.name).translation().head<2>());
      }
      if (!there.empty() && unit(rng_) < 0.5)
        xy = there[std::uniform_int_distribution<std::size_t>(0, there.size() - 1)(rng_)];
      s.base = scene().approach_pose(loc, xy);
    }
    if (!world().in_collision(s)) {
      sim_.set_state(s);
      break;
    }
  }

  // One time in four the gripper holds something that is still in the world.
  if (unit(rng_) < 0.25) {
    std::vector<const SceneObject*> candidates;
    for (const auto& o : scene().objects()) {
      if (world().has_obstacle(o.name) && grasp_width(o) <= robot().profile.gripper_max_opening)
        candidates.push_back(&o);
    }
    if (!candidates.empty())
      hold(candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng_)]->name);
  }
}

void Kitchen::place(const std::string& object, const std::string& place) {
  const auto& o = scene().object(object);
  if (world().held() == object)
    throw SimError("the " + object + " is in the gripper and cannot be placed at the " + place);
  const Location* location = nullptr;
  bool drawer = false;
  for (const auto& loc : scene().locations()) location = loc.name == place ? &loc : location;
  for (const auto& d : scene().drawers()) drawer = drawer || d.name == place;
  if (!location && !drawer) throw SimError("'" + place + "' is no place an object can be at");
  if (location && !location->surface) {
    if (!location->release) throw SimError("nothing can be placed at the " + place);
    if (world().has_obstacle(object)) world().remove_obstacle(object);
    away_[object] = place;
    return;
  }
  // An object that left the world comes back into it for the spot search.
  const bool was_away = !world().has_obstacle(object);
  if (was_away) world().add_obstacle(object, {PlacedShape{o.shape, Eigen::Isometry3d::Identity()}}, o.pose);
  if (!place_object(o, place, true)) {
    if (was_away) world().remove_obstacle(object);
    throw SimError("no free spot for the " + object + " at the " + place);
  }
  away_.erase(object);
}

void Kitchen::stand_at(const std::string& location) {
  RobotState s = sim_.state();
  s.base = scene().location(location).nav;
  if (world().in_collision(s)) throw SimError("the robot cannot stand at the " + location + ": it would collide");
  sim_.set_state(s);
}

bool Kitchen::hold(const std::string& object) {
  const auto& o = scene().object(object);
  if (world().held() || !world().has_obstacle(object) || grasp_width(o) > robot().profile.gripper_max_opening)
    return false;
  const Eigen::Isometry3d before = world().obstacle_pose(object);
  const RobotState empty_handed = sim_.state();
  if (robot().profile.arm_poses.count("carry")) {
    RobotState carrying = empty_handed;
    robot().arm->insert(robot().arm_pose("carry"), carrying.q);
    sim_.set_state(carrying);
  }
  const Eigen::Isometry3d tool = sim_.tip_pose();
  // Where the object hangs when held the way a top-down grasp takes it.
  // A box's narrow side lies across the fingers, which close along the tool's y axis.
  Eigen::Isometry3d held = Eigen::Isometry3d::Identity();
  held.translation() = tool.translation() + tool.linear().col(2) * (0.5 * o.height() - grasp_depth(o, robot().gripper));
  const Eigen::Vector3d x = tool.linear().col(0);
  const double narrow_across = o.shape.dimensions.x() <= o.shape.dimensions.y() ? std::numbers::pi / 2 : 0.0;
  held.linear() = Eigen::AngleAxisd(std::atan2(x.y(), x.x()) + (o.shape.kind == Shape::Kind::Box ? narrow_across : 0.0),
                                    Eigen::Vector3d::UnitZ())
                      .toRotationMatrix();
  world().set_obstacle_pose(object, held);
  sim_.grasp(object);
  if (world().in_collision(sim_.state())) {
    sim_.release();
    world().set_obstacle_pose(object, before);
    sim_.set_state(empty_handed);
    return false;
  }
  return true;
}

}  // namespace saycan::sim
