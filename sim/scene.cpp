#include "sim/scene.hpp"

#include "sim/drawer_clearance.hpp"
#include "sim/json_reader.hpp"
#include "sim/rectangle_overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace saycan::sim {
namespace {

// A shape entry names its kind by its one geometry key: {"box": [x, y, z]},
// {"cylinder": [radius, length]} or {"sphere": radius}.
Shape read_shape(const JsonReader& entry) {
  int kinds = 0;
  Shape shape;
  if (entry.has("box")) {
    ++kinds;
    const auto v = entry.at("box").numbers(3);
    shape = Shape::box(v);
  }
  if (entry.has("cylinder")) {
    ++kinds;
    const auto v = entry.at("cylinder").numbers(2);
    shape = Shape::cylinder(v[0], v[1]);
  }
  if (entry.has("sphere")) {
    ++kinds;
    shape = Shape::sphere(entry.at("sphere").positive());
  }
  if (kinds != 1) entry.fail("expected exactly one of 'box', 'cylinder', 'sphere'");
  return shape;
}

Shape read_shape_checked(const JsonReader& entry) {
  try {
    return read_shape(entry);
  } catch (const SimError& e) {
    const std::string what = e.what();
    if (what.rfind(entry.path(), 0) == 0) throw;
    entry.fail(what);
  }
}

std::vector<PlacedShape> read_placed_shapes(const JsonReader& shapes) {
  if (shapes.size() == 0) shapes.fail("expected at least one shape");
  std::vector<PlacedShape> out;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const auto s = shapes.at(k);
    s.require_object({"box", "cylinder", "sphere", "at"});
    PlacedShape placed;
    placed.shape = read_shape_checked(s);
    placed.origin.translation() = s.at("at").numbers(3);
    out.push_back(std::move(placed));
  }
  return out;
}

}  // namespace

double SceneObject::height() const { return 2.0 * half_extents(shape).z(); }

Eigen::Vector2d SceneObject::footprint(double heading) const {
  const Eigen::Vector3d h = half_extents(shape);
  if (shape.kind != Shape::Kind::Box) return h.head<2>();  // round: the same every way
  const double c = std::abs(std::cos(heading)), s = std::abs(std::sin(heading));
  return {c * h.x() + s * h.y(), s * h.x() + c * h.y()};
}

Scene Scene::load(const std::filesystem::path& file) {
  const auto json = JsonReader::parse_file(file, kMaxSceneBytes, "a scene file");
  const JsonReader root(json, file.filename().string());
  root.require_object({"name", "floor", "start", "furniture", "locations", "objects", "drawers"});
  Scene scene;
  scene.name_ = root.has("name") ? root.at("name").string() : file.stem().string();

  const auto floor = root.at("floor");
  floor.require_object({"min", "max"});
  scene.floor_min_ = floor.at("min").numbers(2);
  scene.floor_max_ = floor.at("max").numbers(2);
  if ((scene.floor_max_.array() <= scene.floor_min_.array()).any()) floor.fail("max must exceed min on both axes");

  std::set<std::string> names;
  const auto furniture = root.at("furniture");
  for (std::size_t i = 0; i < furniture.size(); ++i) {
    const auto f = furniture.at(i);
    f.require_object({"name", "shapes"});
    Furniture item;
    item.name = f.at("name").string();
    if (!names.insert(item.name).second) f.fail("the name '" + item.name + "' is used twice");
    item.shapes = read_placed_shapes(f.at("shapes"));
    scene.furniture_.push_back(std::move(item));
  }

  std::set<std::string> location_names;
  const auto locations = root.at("locations");
  for (std::size_t i = 0; i < locations.size(); ++i) {
    const auto l = locations.at(i);
    l.require_object({"name", "kind", "nav", "surface", "release"});
    Location loc;
    loc.name = l.at("name").string();
    if (!location_names.insert(loc.name).second) l.fail("the location '" + loc.name + "' is defined twice");
    loc.kind = l.at("kind").string();
    const auto nav = l.at("nav").numbers(3);
    loc.nav = {nav[0], nav[1], nav[2]};
    if (l.has("surface")) {
      const auto s = l.at("surface");
      s.require_object({"min", "max", "height"});
      Surface surface{s.at("min").numbers(2), s.at("max").numbers(2), s.at("height").positive()};
      if ((surface.max.array() <= surface.min.array()).any()) s.fail("max must exceed min on both axes");
      loc.surface = surface;
    }
    if (l.has("release")) loc.release = l.at("release").numbers(3);
    scene.locations_.push_back(std::move(loc));
  }

  if (scene.locations_.empty()) locations.fail("expected at least one location");
  scene.start_ = root.has("start") ? root.at("start").string() : scene.locations_.at(0).name;
  if (!location_names.count(scene.start_)) root.at("start").fail("no location named '" + scene.start_ + "'");

  std::map<std::string, const Location*> location_by_name;
  for (const auto& l : scene.locations_) location_by_name[l.name] = &l;
  std::map<std::string, std::vector<std::size_t>> on_surface;  // place -> objects on it
  const auto objects = root.at("objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto o = objects.at(i);
    o.require_object({"name", "category", "box", "cylinder", "sphere", "mass", "at", "xy"});
    SceneObject obj;
    obj.name = o.at("name").string();
    if (!names.insert(obj.name).second) o.fail("the name '" + obj.name + "' is used twice");
    obj.category = o.at("category").string();
    obj.shape = read_shape_checked(o);
    obj.mass = o.at("mass").positive();
    obj.place = o.at("at").string();
    const auto found = location_by_name.find(obj.place);
    const Location* loc = found == location_by_name.end() ? nullptr : found->second;
    if (loc == nullptr || !loc->surface) o.at("at").fail("'" + obj.place + "' is not a location with a surface");
    const Eigen::Vector2d xy = o.at("xy").numbers(2);
    const Eigen::Vector3d half = half_extents(obj.shape);
    if (!loc->surface->contains(xy)) o.at("xy").fail("lies outside the surface of '" + obj.place + "'");
    obj.pose.translation() = Eigen::Vector3d(xy.x(), xy.y(), loc->surface->height + half.z() + 1e-3);
    on_surface[obj.place].push_back(scene.objects_.size());
    scene.object_index_[obj.name] = scene.objects_.size();
    scene.objects_.push_back(std::move(obj));
  }
  for (const auto& [place, members] : on_surface) {
    std::vector<Rectangle> footprints;
    footprints.reserve(members.size());
    for (const std::size_t m : members) {
      const SceneObject& obj = scene.objects_[m];
      const Eigen::Vector2d centre = obj.pose.translation().head<2>(), half = half_extents(obj.shape).head<2>();
      footprints.push_back({centre - half, centre + half});
    }
    if (const auto pair = find_overlap(footprints)) {
      const SceneObject& first = scene.objects_[members[pair->first]];
      const SceneObject& second = scene.objects_[members[pair->second]];
      objects.at(members[pair->second]).fail("'" + second.name + "' overlaps '" + first.name + "' on '" + place + "'");
    }
  }
  if (root.has("drawers")) {
    const auto drawers = root.at("drawers");
    for (std::size_t i = 0; i < drawers.size(); ++i) {
      const auto d = drawers.at(i);
      d.require_object({"name", "location", "axis", "travel", "approach", "shapes", "handle", "interior"});
      Drawer drawer;
      drawer.name = d.at("name").string();
      if (!names.insert(drawer.name).second) d.fail("the name '" + drawer.name + "' is used twice");
      drawer.location = d.at("location").string();
      if (!location_names.count(drawer.location)) d.at("location").fail("no location named '" + drawer.location + "'");
      drawer.axis = d.at("axis").numbers(3);
      if (drawer.axis.norm() < 1e-9) d.at("axis").fail("must not be zero");
      drawer.axis.normalize();
      drawer.travel = d.at("travel").positive();
      const auto approach = d.at("approach").numbers(3);
      drawer.approach = {approach[0], approach[1], approach[2]};
      drawer.shapes = read_placed_shapes(d.at("shapes"));
      drawer.handle = d.at("handle").numbers(3);
      const auto interior = d.at("interior");
      interior.require_object({"min", "max", "height"});
      drawer.interior = {interior.at("min").numbers(2), interior.at("max").numbers(2),
                         interior.at("height").positive()};
      drawer.clearance = drawer_clearance(drawer, scene.furniture_);
      scene.drawers_.push_back(std::move(drawer));
    }
  }
  return scene;
}

const Location& Scene::location(const std::string& name) const {
  for (const auto& l : locations_) {
    if (l.name == name) return l;
  }
  std::string known;
  for (const auto& l : locations_) known += (known.empty() ? "" : ", ") + l.name;
  throw SimError("scene '" + name_ + "' has no location '" + name + "' (known: " + known + ")");
}

const SceneObject& Scene::object(const std::string& name) const {
  if (const auto it = object_index_.find(name); it != object_index_.end()) return objects_[it->second];
  throw SimError("scene '" + name_ + "' has no object '" + name + "'");
}

BasePose Scene::approach_pose(const Location& location, const Eigen::Vector2d& xy) const {
  BasePose pose = location.nav;
  if (!location.surface) return pose;
  const Eigen::Vector2d side(-std::sin(pose.theta), std::cos(pose.theta));
  const Eigen::Vector2d nav(pose.x, pose.y);
  // The slide stays within the surface's extent along the edge: the span of its corners.
  const auto& s = *location.surface;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Eigen::Vector2d& corner :
       {s.min, s.max, Eigen::Vector2d(s.min.x(), s.max.y()), Eigen::Vector2d(s.max.x(), s.min.y())}) {
    lo = std::min(lo, (corner - nav).dot(side));
    hi = std::max(hi, (corner - nav).dot(side));
  }
  const Eigen::Vector2d p = nav + std::clamp((xy - nav).dot(side), lo, hi) * side;
  pose.x = p.x();
  pose.y = p.y();
  return pose;
}

void Scene::populate(CollisionWorld& world) const {
  for (const auto& f : furniture_) world.add_obstacle(f.name, f.shapes, Eigen::Isometry3d::Identity());
  for (const auto& d : drawers_) world.add_obstacle(d.name, d.shapes, d.pose(0.0));
  for (const auto& o : objects_)
    world.add_obstacle(o.name, {PlacedShape{o.shape, Eigen::Isometry3d::Identity()}}, o.pose);
}

}  // namespace saycan::sim
