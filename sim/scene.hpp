// A scene: the floor the base may drive on, furniture (static collision geometry), named
// locations (a navigation pose, and a surface where things can stand), and movable objects
// with their category and default place. Read from JSON (models/scenes/kitchen.json is the
// default kitchen); every entry is validated and errors name the entry.
#pragma once

#include "sim/collision_world.hpp"
#include "sim/robot_state.hpp"
#include "sim/shape.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace saycan::sim {

struct Furniture {
  std::string name;
  std::vector<PlacedShape> shapes;  // in the world frame
};

struct Surface {
  Eigen::Vector2d min;
  Eigen::Vector2d max;
  double height = 0.0;
  bool contains(const Eigen::Vector2d& xy) const {
    return (xy.array() >= min.array()).all() && (xy.array() <= max.array()).all();
  }
};

struct Location {
  std::string name;
  std::string kind;  // counter, table, person, bin
  BasePose nav;      // where the base stands to work there
  std::optional<Surface> surface;
  std::optional<Eigen::Vector3d> release;  // where a held object is let go: a hand, a bin's mouth
};

// The room a drawer leaves a hand reaching in (sim/drawer_clearance.hpp), in metres.
struct DrawerClearance {
  double wall_gap = 0.0;
  double covered = 0.0;
};

// A drawer slides along `axis` from closed (0) to open (`travel`). Its shapes, handle and
// interior are given closed, in the world frame; its obstacle's pose is the slide.
struct Drawer {
  std::string name;
  std::string location;  // the location it belongs to
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double travel = 0.0;
  BasePose approach;  // where the base stands to pull or push it
  std::vector<PlacedShape> shapes;
  Eigen::Vector3d handle = Eigen::Vector3d::Zero();
  Surface interior;           // its floor, closed
  DrawerClearance clearance;  // worked out from its shapes and the furniture when the scene loads

  Eigen::Isometry3d pose(double opening) const { return Eigen::Isometry3d(Eigen::Translation3d(axis * opening)); }
};

struct SceneObject {
  std::string name;
  std::string category;
  Shape shape;  // upright, its origin at its centre
  double mass = 0.0;
  std::string place;  // the location it stands on by default
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double height() const;  // extent along z as it stands
  // Half-extents of its footprint along the world's x and y when turned by `heading` about z.
  Eigen::Vector2d footprint(double heading) const;
};

// A scene file holds at most this: ten thousand times the kitchen's.
inline constexpr std::uint64_t kMaxSceneBytes = std::uint64_t{64} << 20;

class Scene {
 public:
  static Scene load(const std::filesystem::path& file);

  const std::string& name() const { return name_; }
  const Eigen::Vector2d& floor_min() const { return floor_min_; }
  const Eigen::Vector2d& floor_max() const { return floor_max_; }
  const std::string& start_location() const { return start_; }
  const std::vector<Furniture>& furniture() const { return furniture_; }
  const std::vector<Location>& locations() const { return locations_; }
  const std::vector<SceneObject>& objects() const { return objects_; }
  const std::vector<Drawer>& drawers() const { return drawers_; }

  const Location& location(const std::string& name) const;  // throws SimError listing names
  const SceneObject& object(const std::string& name) const;

  // Where the base stands to reach `xy` on the location's surface: the location's navigation
  // pose slid along the surface edge until the point is straight ahead, as a person would
  // step along a counter. Without a surface it is the navigation pose.
  BasePose approach_pose(const Location& location, const Eigen::Vector2d& xy) const;

  // Adds the furniture, the drawers (closed) and every object at its default pose.
  void populate(CollisionWorld& world) const;

 private:
  std::string name_;
  Eigen::Vector2d floor_min_, floor_max_;
  std::string start_;
  std::vector<Furniture> furniture_;
  std::vector<Location> locations_;
  std::vector<SceneObject> objects_;
  std::map<std::string, std::size_t, std::less<>> object_index_;  // name -> index in objects_
  std::vector<Drawer> drawers_;
};

}  // namespace saycan::sim
