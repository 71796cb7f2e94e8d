#include "sim/robot_digest.hpp"

#include "sim/binary_io.hpp"
#include "sim/regular_file.hpp"
#include "sim/shape.hpp"

#include <cstdio>
#include <map>

namespace saycan::sim {

Digest::Digest() : hash_(fnv1a64({})) {}

void Digest::add(std::span<const std::uint8_t> bytes) {
  ByteWriter length;
  length.u64(bytes.size());
  hash_ = fnv1a64(bytes, fnv1a64(length.bytes(), hash_));
}

void Digest::add_file(const std::filesystem::path& file) {
  add(RegularFile(file, "a robot file").read_all_bytes(kMaxMeshBytes));
}

void add_robot_files(Digest& digest, const RobotModel& model, const std::filesystem::path& urdf, MeshPaths paths) {
  digest.add_file(urdf);
  // By the name they enter with, so that the order is the same wherever the folder is.
  std::map<std::string, std::string> meshes;
  for (const auto& link : model.links())
    for (const auto& c : link.collisions) {
      if (c.shape.kind != Shape::Kind::Mesh) continue;
      const std::filesystem::path file = c.shape.mesh_file;
      const auto name = paths == MeshPaths::Resolved ? file
                                                     : std::filesystem::weakly_canonical(file).lexically_relative(
                                                           std::filesystem::weakly_canonical(urdf).parent_path());
      meshes.emplace(name.generic_string(), c.shape.mesh_file);
    }
  for (const auto& [name, file] : meshes) {
    digest.add(name);
    digest.add_file(file);
  }
}

std::string robot_files_digest(const RobotModel& model, const std::filesystem::path& urdf) {
  Digest d;
  add_robot_files(d, model, urdf, MeshPaths::RelativeToUrdf);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(d.value()));
  return text;
}

}  // namespace saycan::sim
