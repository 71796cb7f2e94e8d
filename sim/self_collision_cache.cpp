#include "sim/self_collision_cache.hpp"

#include "base/byte_reader.hpp"
#include "sim/binary_io.hpp"
#include "sim/cache_dir.hpp"
#include "sim/regular_file.hpp"
#include "sim/robot_digest.hpp"
#include "sim/self_collision_sampling.hpp"

#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace saycan::sim {
namespace {

constexpr std::string_view kMagic = "SAYCANSC";
constexpr std::uint32_t kFormatVersion = 1;
// The sampling every robot is loaded with; both are in the digest.
constexpr int kSamples = kSelfCollisionSamples;
constexpr std::uint64_t kSeed = kSelfCollisionSeed;
// magic, format version, digest, link count, pair count; then 9 bytes a pair; then the checksum.
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 4 + 4;
constexpr std::size_t kPairBytes = 4 + 4 + 1;

std::uint64_t digest_of(const RobotModel& model, const std::filesystem::path& urdf,
                        const std::filesystem::path& profile) {
  Digest d;
  d.add(std::to_string(SelfCollisionMatrix::kAlgorithmVersion) + " " + std::to_string(kSamples) + " " +
        std::to_string(kSeed));
  add_robot_files(d, model, urdf, MeshPaths::Resolved);
  if (profile.empty()) d.add("");
  else d.add_file(profile);
  return d.value();
}

std::vector<std::uint8_t> encode(const SelfCollisionMatrix& m, std::uint64_t digest) {
  ByteWriter w;
  w.raw(kMagic);
  w.u32(kFormatVersion);
  w.u64(digest);
  w.u32(static_cast<std::uint32_t>(m.link_count()));
  w.u32(static_cast<std::uint32_t>(m.pairs().size()));
  for (const auto& p : m.pairs()) {
    w.i32(p.first);
    w.i32(p.second);
    w.u8(static_cast<std::uint8_t>(p.reason));
  }
  w.checksum();
  return std::move(w.bytes());
}

std::vector<int> links_with_geometry(const RobotModel& model) {
  std::vector<int> links;
  for (int l = 0; l < static_cast<int>(model.links().size()); ++l)
    if (!model.links()[l].collisions.empty()) links.push_back(l);
  return links;
}

std::size_t pair_count(std::size_t links_with_geometry) {
  return links_with_geometry < 2 ? 0 : links_with_geometry * (links_with_geometry - 1) / 2;
}

std::uintmax_t file_size_for(const RobotModel& model) {
  return kHeaderBytes + pair_count(links_with_geometry(model).size()) * kPairBytes + 8;
}

// The matrix, when the bytes are exactly what encode() wrote for this model and digest. The
// pairs must be the model's pairs of links with geometry, in compute()'s order, so that a
// matrix of another robot (or garbage that happens to checksum) is never taken for this one.
std::optional<SelfCollisionMatrix> decode(std::span<const std::uint8_t> bytes, const RobotModel& model,
                                          std::uint64_t digest) {
  const int links = static_cast<int>(model.links().size());
  const std::vector<int> with_geometry = links_with_geometry(model);
  const std::size_t g = with_geometry.size();
  if (bytes.size() != file_size_for(model)) return std::nullopt;
  try {
    base::ByteReader r(bytes);
    if (r.raw(kMagic.size(), "magic") != kMagic || r.u32("format version") != kFormatVersion ||
        r.u64("digest") != digest || r.i32("link count") != links || r.u32("pair count") != pair_count(g)) {
      return std::nullopt;
    }
    std::vector<SelfCollisionMatrix::Pair> pairs;
    pairs.reserve(pair_count(g));
    for (std::size_t a = 0; a < g; ++a) {
      for (std::size_t b = a + 1; b < g; ++b) {
        SelfCollisionMatrix::Pair p;
        p.first = r.i32("pair");
        p.second = r.i32("pair");
        const std::uint8_t reason = r.u8("reason");
        if (p.first != with_geometry[a] || p.second != with_geometry[b]) return std::nullopt;
        if (reason > static_cast<std::uint8_t>(SelfCollisionMatrix::Reason::Never)) return std::nullopt;
        p.reason = static_cast<SelfCollisionMatrix::Reason>(reason);
        pairs.push_back(p);
      }
    }
    const std::uint64_t computed = fnv1a64(r.consumed());
    if (r.u64("checksum") != computed) return std::nullopt;
    return SelfCollisionMatrix::from_pairs(links, std::move(pairs));
  } catch (const base::TruncatedRead&) {
    return std::nullopt;
  }
}

}  // namespace

SelfCollisionMatrix cached_self_collision_matrix(const RobotModel& model, const std::filesystem::path& urdf,
                                                 const std::filesystem::path& profile,
                                                 const std::filesystem::path& dir) {
  if (dir.empty()) return SelfCollisionMatrix::compute(model, kSamples, kSeed);
  std::filesystem::path file;
  std::uint64_t digest = 0;
  try {
    digest = digest_of(model, urdf, profile);
    file = cache_file(dir, "self_collision", digest);
    std::error_code ec;
    // A file of another size than this robot's matrix is not read at all, however large.
    if (std::filesystem::is_regular_file(file, ec) && std::filesystem::file_size(file, ec) == file_size_for(model)) {
      if (auto m =
              decode(RegularFile(file, "a self-collision cache").read_all_bytes(file_size_for(model)), model, digest)) {
        return std::move(*m);
      }
    }
  } catch (const std::exception&) {
    // An input that cannot be read now (a mesh replaced while we looked) or a cache file that
    // cannot: either way the matrix is computed, and written when the digest is known.
  }
  auto matrix = SelfCollisionMatrix::compute(model, kSamples, kSeed);
  if (!file.empty()) {
    try {
      std::filesystem::create_directories(dir);
      write_file_atomically(file, encode(matrix, digest));
    } catch (const std::exception&) {
      // A read-only or missing cache folder: this start paid the sampling, the next will too.
    }
  }
  return matrix;
}

}  // namespace saycan::sim
