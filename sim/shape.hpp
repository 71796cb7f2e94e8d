// A collision shape: a primitive or a triangle mesh, with its FCL geometry built once and
// shared by every collision world that uses it (copying a world must not rebuild a BVH).
#pragma once

#include <fcl/geometry/collision_geometry.h>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>

namespace saycan::sim {

// A mesh file (STL, COLLADA, OBJ, ...) holds at most this.
inline constexpr std::uint64_t kMaxMeshBytes = std::uint64_t{64} << 20;

struct Shape {
  enum class Kind { Box, Cylinder, Sphere, Mesh };

  Kind kind = Kind::Box;
  // Box: full extents x, y, z. Cylinder: radius, length (along z). Sphere: radius.
  // Mesh: the scale applied to the file's vertices.
  Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();
  std::string mesh_file;  // Mesh only: the resolved path it was read from
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  // Mesh only: the convex hull of its vertices (an fcl::Convex), which the planning loop checks
  // instead of the mesh (sim/collision_world.hpp); null when the vertices span no volume.
  std::shared_ptr<fcl::CollisionGeometryd> hull;
  double bounding_radius = 0.0;  // of a sphere about the shape's origin that holds it

  static Shape box(const Eigen::Vector3d& size);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);
  // Reads STL, DAE, OBJ (anything assimp reads) into a BVH, and its hull through the hull cache
  // (sim/hull_cache.hpp); throws SimError naming the file.
  static Shape mesh(const std::string& path, const Eigen::Vector3d& scale);

  std::string describe() const;
};

// Half its extents along its own axes, upright (a cylinder's along z); a mesh's from its
// bounding sphere.
Eigen::Vector3d half_extents(const Shape& s);

// Places a shape in its parent frame: a link's collision element or a piece of furniture.
struct PlacedShape {
  Shape shape;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

}  // namespace saycan::sim
