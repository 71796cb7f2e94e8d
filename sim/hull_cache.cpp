#include "sim/hull_cache.hpp"

#include "base/byte_reader.hpp"
#include "sim/binary_io.hpp"
#include "sim/cache_dir.hpp"
#include "sim/regular_file.hpp"
#include "sim/robot_digest.hpp"

#include <bit>
#include <string_view>
#include <system_error>

namespace saycan::sim {
namespace {

constexpr std::string_view kMagic = "SAYCANCH";
constexpr std::uint32_t kFormatVersion = 1;
// Changes whenever convex_hull() may give another hull for the same points.
constexpr std::string_view kHullVersion = "quickhull 1";
// magic, format version, digest, vertex count, triangle count; 24 bytes a vertex, 12 a
// triangle; the checksum.
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 4 + 4;
constexpr std::size_t kVertexBytes = 3 * 8;
constexpr std::size_t kTriangleBytes = 3 * 4;

// A closed triangulated hull of V vertices has 2V - 4 triangles (Euler), so the vertex count
// alone fixes the file's size.
std::size_t triangles_for(std::size_t vertices) { return 2 * vertices - 4; }
std::size_t file_size_for(std::size_t vertices) {
  return kHeaderBytes + vertices * kVertexBytes + triangles_for(vertices) * kTriangleBytes + 8;
}

}  // namespace

std::uint64_t hull_digest(std::span<const Eigen::Vector3d> points) {
  ByteWriter w;
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) w.f64(p[k]);
  }
  Digest d;
  d.add(kHullVersion);
  d.add(w.bytes());
  return d.value();
}

std::filesystem::path hull_cache_file(const std::filesystem::path& dir, std::uint64_t digest) {
  return cache_file(dir, "hull", digest);
}

std::vector<std::uint8_t> encode_hull(const ConvexHull& hull, std::uint64_t digest) {
  ByteWriter w;
  w.raw(kMagic);
  w.u32(kFormatVersion);
  w.u64(digest);
  w.u32(static_cast<std::uint32_t>(hull.vertices.size()));
  w.u32(static_cast<std::uint32_t>(hull.triangles.size()));
  for (const auto& v : hull.vertices) {
    for (int k = 0; k < 3; ++k) w.f64(v[k]);
  }
  for (const auto& t : hull.triangles) {
    for (int k = 0; k < 3; ++k) w.i32(t[k]);
  }
  w.checksum();
  return std::move(w.bytes());
}

std::optional<ConvexHull> decode_hull(std::span<const std::uint8_t> bytes, std::uint64_t digest,
                                      std::size_t max_vertices) {
  try {
    base::ByteReader r(bytes);
    if (r.raw(kMagic.size(), "magic") != kMagic || r.u32("format version") != kFormatVersion ||
        r.u64("digest") != digest) {
      return std::nullopt;
    }
    const std::size_t vertices = r.u32("vertex count");
    const std::size_t triangles = r.u32("triangle count");
    if (vertices < 4 || vertices > max_vertices || triangles != triangles_for(vertices) ||
        bytes.size() != file_size_for(vertices)) {
      return std::nullopt;
    }
    ConvexHull hull;
    hull.dimension = 3;
    hull.vertices.resize(vertices);
    for (auto& v : hull.vertices) {
      for (int k = 0; k < 3; ++k) v[k] = std::bit_cast<double>(r.u64("vertex"));
      if (!v.allFinite()) return std::nullopt;
    }
    hull.triangles.resize(triangles);
    for (auto& t : hull.triangles) {
      for (int k = 0; k < 3; ++k) t[k] = r.i32("triangle");
    }
    const std::uint64_t computed = fnv1a64(r.consumed());
    if (r.u64("checksum") != computed || !is_closed_hull(hull)) return std::nullopt;
    return hull;
  } catch (const base::TruncatedRead&) {
    return std::nullopt;
  }
}

HullLookup cached_convex_hull(std::span<const Eigen::Vector3d> points, const std::filesystem::path& dir) {
  if (dir.empty()) return {convex_hull(points), false};
  const std::uint64_t digest = hull_digest(points);
  const auto file = hull_cache_file(dir, digest);
  try {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    // Only a file of a size some hull of these points could have is read at all.
    if (!ec && points.size() >= 4 && size >= file_size_for(4) && size <= file_size_for(points.size())) {
      const auto bytes = RegularFile(file, "a hull cache file").read_all_bytes(file_size_for(points.size()));
      if (auto hull = decode_hull(bytes, digest, points.size())) return {std::move(*hull), true};
    }
  } catch (const std::exception&) {
    // A cache file that cannot be read now: the hull is computed and the file written again.
  }
  HullLookup computed{convex_hull(points), false};
  if (computed.hull.dimension == 3) {
    try {
      std::filesystem::create_directories(dir);
      write_file_atomically(file, encode_hull(computed.hull, digest));
    } catch (const std::exception&) {
      // A read-only or missing cache folder: the next load computes it again.
    }
  }
  return computed;
}

}  // namespace saycan::sim
