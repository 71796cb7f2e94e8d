// A digest of what a robot's collision geometry is made from: the URDF's bytes and every
// collision mesh's path and bytes. The self-collision cache keys its files by it and an SRDF
// made by `saycan robot-setup` records it, so that a matrix sampled for another URDF or other
// meshes is never taken for this robot's.
#pragma once

#include "sim/robot_model.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace saycan::sim {

// FNV-1a 64 over pieces given one after the other. Each piece goes in with its length first,
// so that bytes moved from one piece to the next (a URDF shortened by what a mesh path gained)
// change the digest.
class Digest {
 public:
  Digest();
  void add(std::span<const std::uint8_t> bytes);
  void add(std::string_view text) { add({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}); }
  // A robot file, each read before by its own reader within its cap: a mesh's is the largest.
  void add_file(const std::filesystem::path& file);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_;
};

// How a mesh's path enters the digest: as resolved, for the cache on this machine, where
// package:// may resolve elsewhere in another shell; or relative to the URDF's folder, for an
// SRDF, which moves with the robot's folder to another checkout.
enum class MeshPaths { Resolved, RelativeToUrdf };

// Adds `urdf`'s bytes, then each collision mesh of `model` (read from `urdf`): its path, as
// `paths` says, and its bytes. Throws SimError when a file cannot be read.
void add_robot_files(Digest& digest, const RobotModel& model, const std::filesystem::path& urdf, MeshPaths paths);

// The digest of add_robot_files alone, mesh paths relative to the URDF, as the 16 hex digits
// an SRDF records.
std::string robot_files_digest(const RobotModel& model, const std::filesystem::path& urdf);

}  // namespace saycan::sim
