#include "sim/shape.hpp"

#include "sim/cache_dir.hpp"
#include "sim/error.hpp"
#include "sim/hull_cache.hpp"
#include "sim/regular_file.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

namespace saycan::sim {
namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << "shape " << what << " must be a positive finite number, got " << value;
    throw SimError(msg.str());
  }
}

// Collects the triangles of every mesh in the node tree with the node transforms applied, so
// that a DAE file with nested nodes lands where its author placed it.
void collect_triangles(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                       const Eigen::Vector3d& scale, std::vector<fcl::Vector3d>& vertices,
                       std::vector<fcl::Triangle>& triangles) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    if (node.mMeshes[m] >= scene.mNumMeshes) continue;
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const auto base = vertices.size();
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      bool in_range = true;
      for (unsigned k = 0; k < 3; ++k) in_range = in_range && face.mIndices[k] < mesh.mNumVertices;
      if (!in_range) continue;
      triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    collect_triangles(scene, *node.mChildren[c], transform, scale, vertices, triangles);
  }
}

struct MeshBuild {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  std::shared_ptr<fcl::CollisionGeometryd> hull;
  double bounding_radius;
};

std::shared_ptr<fcl::CollisionGeometryd> fcl_convex(const ConvexHull& hull) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(hull.vertices.begin(), hull.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * hull.triangles.size());
  for (const auto& t : hull.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  auto convex = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()), faces);
  convex->computeLocalAABB();
  return convex;
}

MeshBuild build_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  // Checked here, since Assimp would wait on a FIFO and read a device for ever; Assimp reads
  // the file itself, so that a mesh finds the files it names beside it.
  try {
    if (RegularFile(path, "a mesh file").size() > kMaxMeshBytes) {
      throw SimError("mesh file '" + path + "' holds more than " + byte_count_text(kMaxMeshBytes) +
                     ", the limit for a mesh file");
    }
  } catch (const FileReadError& e) {
    throw SimError("mesh file " + std::string(e.what()));
  }
  Assimp::Importer importer;
  // Assimp turns a COLLADA file marked Z_UP into its own Y-up convention; URDF meshes are
  // authored Z-up and ROS tools show them as written, so a Z-up .dae would lie on its side.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw SimError("mesh file '" + path + "' could not be read: " + importer.GetErrorString());
  }
  std::vector<fcl::Vector3d> vertices;
  std::vector<fcl::Triangle> triangles;
  collect_triangles(*scene, *scene->mRootNode, aiMatrix4x4(), scale, vertices, triangles);
  if (triangles.empty()) throw SimError("mesh file '" + path + "' holds no triangles");
  // A damaged binary STL reads as whatever floats its bytes make; NaN would poison the BVH
  // and every distance computed against it.
  for (const auto& v : vertices) {
    if (!v.allFinite()) throw SimError("mesh file '" + path + "' has a vertex that is not a finite number");
  }

  double radius = 0.0;
  for (const auto& v : vertices) radius = std::max(radius, v.norm());
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  model->addSubModel(vertices, triangles);
  model->endModel();
  model->computeLocalAABB();
  const auto lookup = cached_convex_hull(vertices, cache_dir());
  return {model, lookup.hull.dimension == 3 ? fcl_convex(lookup.hull) : nullptr, radius};
}

}  // namespace

Shape Shape::box(const Eigen::Vector3d& size) {
  for (int i = 0; i < 3; ++i) require_positive(size[i], "box size");
  Shape s;
  s.kind = Kind::Box;
  s.dimensions = size;
  s.geometry = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
  s.bounding_radius = 0.5 * size.norm();
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  require_positive(radius, "cylinder radius");
  require_positive(length, "cylinder length");
  Shape s;
  s.kind = Kind::Cylinder;
  s.dimensions = {radius, length, 0.0};
  s.geometry = std::make_shared<fcl::Cylinderd>(radius, length);
  s.bounding_radius = std::hypot(radius, 0.5 * length);
  return s;
}

Shape Shape::sphere(double radius) {
  require_positive(radius, "sphere radius");
  Shape s;
  s.kind = Kind::Sphere;
  s.dimensions = {radius, 0.0, 0.0};
  s.geometry = std::make_shared<fcl::Sphered>(radius);
  s.bounding_radius = radius;
  return s;
}

Shape Shape::mesh(const std::string& path, const Eigen::Vector3d& scale) {
  for (int i = 0; i < 3; ++i) require_positive(scale[i], "mesh scale");
  // The same file at the same scale is one BVH however many links or worlds use it; its size
  // and modification time are part of the key, so that a file rewritten in place is read again.
  static std::mutex cache_mutex;
  static std::map<std::tuple<std::string, std::array<double, 3>, std::uintmax_t, std::int64_t>, MeshBuild> cache;
  std::error_code size_error, time_error;
  const std::uintmax_t size = std::filesystem::file_size(path, size_error);
  const auto written = std::filesystem::last_write_time(path, time_error);
  const auto key = std::make_tuple(
      path, std::array<double, 3>{scale.x(), scale.y(), scale.z()}, size_error ? std::uintmax_t{0} : size,
      time_error ? std::int64_t{0} : static_cast<std::int64_t>(written.time_since_epoch().count()));
  MeshBuild build;
  {
    std::lock_guard lock(cache_mutex);
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, build_mesh(path, scale)).first;
    build = it->second;
  }
  Shape s;
  s.kind = Kind::Mesh;
  s.dimensions = scale;
  s.mesh_file = path;
  s.geometry = build.geometry;
  s.hull = build.hull;
  s.bounding_radius = build.bounding_radius;
  return s;
}

std::string Shape::describe() const {
  std::ostringstream out;
  switch (kind) {
    case Kind::Box: out << "box " << dimensions.x() << "x" << dimensions.y() << "x" << dimensions.z(); break;
    case Kind::Cylinder: out << "cylinder r=" << dimensions.x() << " l=" << dimensions.y(); break;
    case Kind::Sphere: out << "sphere r=" << dimensions.x(); break;
    case Kind::Mesh: out << "mesh " << mesh_file; break;
  }
  return out.str();
}

Eigen::Vector3d half_extents(const Shape& s) {
  switch (s.kind) {
    case Shape::Kind::Box: return 0.5 * s.dimensions;
    case Shape::Kind::Cylinder: return {s.dimensions.x(), s.dimensions.x(), 0.5 * s.dimensions.y()};
    case Shape::Kind::Sphere: return Eigen::Vector3d::Constant(s.dimensions.x());
    case Shape::Kind::Mesh: break;
  }
  return Eigen::Vector3d::Constant(s.bounding_radius);
}

}  // namespace saycan::sim
