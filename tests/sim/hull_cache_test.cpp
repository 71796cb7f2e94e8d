// A mesh's hull is computed once and kept in the cache folder: read again while the mesh is
// the same, missed (and made anew) once it changes, and never taken from a file that does not
// check out whole.
#include "sim/hull_cache.hpp"
#include "sim/binary_io.hpp"
#include "sim/robot_model.hpp"
#include "support/meshed_robot.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

using namespace saycan::sim;
using saycan::test::ScopedEnv;
using saycan::test::TempDir;

namespace {

std::vector<Eigen::Vector3d> cloud(double size) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 200; ++i) {
    const double a = 0.37 * i, b = 0.11 * i;
    points.emplace_back(size * std::cos(a) * std::sin(b), size * std::sin(a) * std::sin(b), size * std::cos(b));
  }
  return points;
}

std::vector<std::uint8_t> bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

bool same_hull(const ConvexHull& a, const ConvexHull& b) {
  return a.dimension == b.dimension && a.vertices == b.vertices && a.triangles == b.triangles;
}

// What encode_hull writes for `hull`, with the checksum made right again after an edit.
std::vector<std::uint8_t> resealed(std::vector<std::uint8_t> bytes) {
  bytes.resize(bytes.size() - 8);
  const std::uint64_t sum = fnv1a64(bytes);
  for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<std::uint8_t>(sum >> (8 * i)));
  return bytes;
}

}  // namespace

TEST(HullCache, WrittenOnceThenReadWhileThePointsAreTheSame) {
  TempDir dir;
  const auto points = cloud(0.1);
  const auto first = cached_convex_hull(points, dir.path());
  EXPECT_FALSE(first.from_cache);
  ASSERT_EQ(first.hull.dimension, 3);
  const auto file = hull_cache_file(dir.path(), hull_digest(points));
  ASSERT_TRUE(std::filesystem::exists(file));

  const auto second = cached_convex_hull(points, dir.path());
  EXPECT_TRUE(second.from_cache);
  EXPECT_TRUE(same_hull(first.hull, second.hull));

  // Other points (a mesh edited, or scaled otherwise) are another file.
  const auto other = cloud(0.2);
  EXPECT_NE(hull_digest(other), hull_digest(points));
  const auto third = cached_convex_hull(other, dir.path());
  EXPECT_FALSE(third.from_cache);
  EXPECT_TRUE(std::filesystem::exists(hull_cache_file(dir.path(), hull_digest(other))));
}

TEST(HullCache, ADamagedFileIsIgnoredAndRewritten) {
  TempDir dir;
  const auto points = cloud(0.1);
  const auto made = cached_convex_hull(points, dir.path());
  const auto file = hull_cache_file(dir.path(), hull_digest(points));
  const auto good = bytes_of(file);

  auto flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  put(file, flipped);
  const auto again = cached_convex_hull(points, dir.path());
  EXPECT_FALSE(again.from_cache);
  EXPECT_TRUE(same_hull(again.hull, made.hull));
  EXPECT_EQ(bytes_of(file), good);  // rewritten whole

  put(file, std::vector<std::uint8_t>(good.begin(), good.begin() + static_cast<long>(good.size() / 3)));
  EXPECT_FALSE(cached_convex_hull(points, dir.path()).from_cache);
  EXPECT_TRUE(cached_convex_hull(points, dir.path()).from_cache);
}

TEST(HullCache, NoFolderOrAnUnwritableOneOnlyCostsTheComputing) {
  const auto points = cloud(0.1);
  const auto none = cached_convex_hull(points, {});
  EXPECT_FALSE(none.from_cache);
  EXPECT_EQ(none.hull.dimension, 3);
  const auto blocked = cached_convex_hull(points, "/proc/saycan-no-cache");
  EXPECT_FALSE(blocked.from_cache);
  EXPECT_TRUE(same_hull(none.hull, blocked.hull));
  // Flat points make no solid, so nothing is written for them.
  TempDir dir;
  const std::vector<Eigen::Vector3d> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_EQ(cached_convex_hull(flat, dir.path()).hull.dimension, 2);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(HullCache, DecodeRefusesWhatDoesNotCheckOut) {
  const auto points = cloud(0.1);
  const auto hull = convex_hull(points);
  const std::uint64_t digest = hull_digest(points);
  const auto bytes = encode_hull(hull, digest);
  ASSERT_TRUE(decode_hull(bytes, digest, points.size()).has_value());

  EXPECT_FALSE(decode_hull(bytes, digest + 1, points.size()));         // another mesh's
  EXPECT_FALSE(decode_hull(bytes, digest, hull.vertices.size() - 1));  // more vertices than the mesh
  EXPECT_FALSE(decode_hull({}, digest, points.size()));
  EXPECT_FALSE(decode_hull(std::span(bytes).first(bytes.size() - 1), digest, points.size()));
  auto longer = bytes;
  longer.push_back(0);
  EXPECT_FALSE(decode_hull(longer, digest, points.size()));

  // Edits that keep the checksum right: a count past the size, a vertex that is not a number,
  // a triangle that leaves the surface open.
  constexpr std::size_t kVertexCount = 8 + 4 + 8, kFirstVertex = kVertexCount + 8;
  auto counted = bytes;
  counted[kVertexCount + 3] = 0xff;
  EXPECT_FALSE(decode_hull(resealed(counted), digest, ~std::size_t{0}));
  auto nan = bytes;
  ASSERT_GT(nan.size(), kFirstVertex + 8);
  std::fill_n(nan.begin() + static_cast<long>(kFirstVertex), 8, std::uint8_t{0xff});
  EXPECT_FALSE(decode_hull(resealed(nan), digest, points.size()));
  auto open = bytes;
  const std::size_t first_triangle = kFirstVertex + 24 * hull.vertices.size();
  open[first_triangle] = open[first_triangle + 4];  // its first index repeated
  EXPECT_FALSE(decode_hull(resealed(open), digest, points.size()));
}

TEST(HullCache, AMeshLoadsWithItsHullAndAnEditedMeshGetsANewOne) {
  TempDir dir;
  const ScopedEnv cache("SAYCAN_CACHE_DIR", (dir / "cache").string());
  dir.write("part.stl", saycan::test::binary_stl(saycan::test::cylinder_mesh(0.05f, 0.2f)));
  const auto first = Shape::mesh((dir / "part.stl").string(), Eigen::Vector3d::Ones());
  ASSERT_TRUE(first.hull);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "cache"), {}), 1);

  dir.write("part.stl", saycan::test::binary_stl(saycan::test::box_mesh({0.1f, 0.2f, 0.3f})));
  const auto edited = Shape::mesh((dir / "part.stl").string(), Eigen::Vector3d::Ones());
  ASSERT_TRUE(edited.hull);
  EXPECT_NE(edited.hull, first.hull);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "cache"), {}), 2);
  EXPECT_NEAR(edited.hull->aabb_local.max_.z(), 0.15, 1e-6);
}
