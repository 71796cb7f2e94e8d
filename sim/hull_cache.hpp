// The convex hulls of collision meshes, kept in the cache folder (sim/cache_dir.hpp) beside the
// self-collision matrices: `hull-DIGEST.bin`, one file per mesh, named by a digest of the
// mesh's vertices as loaded (scale applied) and of the hull code's version, so that a mesh that
// changes, or is scaled otherwise, misses the cache instead of reading another mesh's hull. A
// file is used only when it checks out whole (size, digest, counts, finite vertices, a closed
// surface, checksum); any other is ignored and rewritten atomically. A cache that cannot be
// read or written only costs computing the hull again.
#pragma once

#include "sim/convex_hull.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

namespace saycan::sim {

struct HullLookup {
  ConvexHull hull;
  bool from_cache = false;
};

// The hull of `points`, from `dir` when a file there holds it, else computed (and written there
// when it is a solid). An empty `dir` computes without a cache.
HullLookup cached_convex_hull(std::span<const Eigen::Vector3d> points, const std::filesystem::path& dir);

// What names a hull's file: the points and the version of the hull code.
std::uint64_t hull_digest(std::span<const Eigen::Vector3d> points);
std::filesystem::path hull_cache_file(const std::filesystem::path& dir, std::uint64_t digest);

// The file's bytes, and back: a solid hull when `bytes` are exactly what encode_hull wrote for
// `digest`, with at most `max_vertices` vertices (a hull has no more than its mesh); nullopt
// for anything else. The reader of a file of untrusted bytes: every count is checked against
// the size before anything is allocated.
std::vector<std::uint8_t> encode_hull(const ConvexHull& hull, std::uint64_t digest);
std::optional<ConvexHull> decode_hull(std::span<const std::uint8_t> bytes, std::uint64_t digest,
                                      std::size_t max_vertices);

}  // namespace saycan::sim
