// The self-collision matrix is sampled once per robot and read back on later loads; a cache
// file that does not check out is ignored and replaced, and a cache that cannot be written
// costs only the time.
#include "same_matrix.hpp"
#include "sim/cache_dir.hpp"
#include "sim/robot.hpp"
#include "sim/self_collision_matrix.hpp"
#include "support/file_text.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

using namespace saycan::sim;
using saycan::sim::test::expect_same_matrix;
using saycan::test::file_text;
using saycan::test::ScopedEnv;
using saycan::test::TempDir;

namespace {

const std::filesystem::path kShipped = SAYCAN_MODELS_DIR "/robot";

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

std::vector<std::filesystem::path> files_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::exists(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
  return files;
}

ino_t inode(const std::filesystem::path& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return st.st_ino;
}

class SelfCollisionCache : public ::testing::Test {
 protected:
  SelfCollisionCache() {
    dir_.write("robot/saycan_robot.urdf", file_text(kShipped / "saycan_robot.urdf"));
    // Without its SRDF, whose matrix a load would read instead.
    auto profile = nlohmann::json::parse(file_text(kShipped / "saycan_robot.json"));
    profile.erase("srdf");
    profile_ = dir_.write("robot/saycan_robot.json", profile.dump(2));
  }

  // What sampling gives, without any cache.
  static const SelfCollisionMatrix& sampled() {
    static const Robot robot = [] {
      const ScopedEnv no_cache("SAYCAN_CACHE_DIR", "/proc/saycan-no-cache");
      return Robot::from_profile(RobotProfile::load(kShipped / "saycan_robot.json"));
    }();
    return *robot.self_collision;
  }

  TempDir dir_;
  std::filesystem::path profile_;
  std::filesystem::path cache_ = dir_ / "cache";
  ScopedEnv env_{"SAYCAN_CACHE_DIR", cache_.string()};
};

TEST_F(SelfCollisionCache, TheSecondLoadReadsTheMatrixTheFirstWrote) {
  const Robot first = Robot::load(profile_);
  const auto files = files_in(cache_);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].extension(), ".bin");
  const ino_t written = inode(files[0]);
  const std::string bytes = file_text(files[0]);

  const Robot second = Robot::load(profile_);
  // Not written again: the same file, byte for byte (a rewrite renames a new file over it).
  EXPECT_EQ(inode(files[0]), written);
  EXPECT_EQ(file_text(files[0]), bytes);
  EXPECT_EQ(files_in(cache_).size(), 1u);
  expect_same_matrix(*second.self_collision, *first.self_collision);
  expect_same_matrix(*second.self_collision, sampled());
}

TEST_F(SelfCollisionCache, AChangedProfileOrUrdfIsADifferentEntry) {
  Robot::load(profile_);
  write_text(profile_, file_text(profile_) + "\n");
  Robot::load(profile_);
  EXPECT_EQ(files_in(cache_).size(), 2u);
  const auto urdf = dir_ / "robot" / "saycan_robot.urdf";
  write_text(urdf, file_text(urdf) + "\n<!-- edited -->\n");
  Robot::load(profile_);
  EXPECT_EQ(files_in(cache_).size(), 3u);
}

TEST_F(SelfCollisionCache, ACorruptFileIsIgnoredAndReplaced) {
  Robot::load(profile_);
  const auto files = files_in(cache_);
  ASSERT_EQ(files.size(), 1u);
  const std::string good = file_text(files[0]);
  ASSERT_GT(good.size(), 40u);

  // Another robot's file, whole and valid, under this one's name: its digest gives it away.
  dir_.write("other/saycan_robot.urdf", file_text(kShipped / "saycan_robot.urdf"));
  Robot::load(dir_.write("other/saycan_robot.json", file_text(profile_) + " "));
  std::string foreign;
  for (const auto& f : files_in(cache_))
    if (f != files[0]) foreign = file_text(f);
  ASSERT_EQ(foreign.size(), good.size());

  std::string flipped = good;
  flipped[good.size() - 20] ^= 0x01;  // a reason byte: the checksum no longer matches
  const std::string corruptions[] = {flipped, foreign, good.substr(0, good.size() / 2), good + "x", "not a matrix", ""};
  for (const auto& bad : corruptions) {
    SCOPED_TRACE(bad.size());
    write_text(files[0], bad);
    const Robot robot = Robot::load(profile_);
    expect_same_matrix(*robot.self_collision, sampled());
    EXPECT_EQ(file_text(files[0]), good);
  }
}

TEST_F(SelfCollisionCache, ACacheThatCannotBeWrittenStillLoads) {
  // A file where the cache folder should be: no folder can be made there (not even by root,
  // for whom permission bits would not stop a write).
  write_text(dir_ / "blocker", "");
  const ScopedEnv blocked("SAYCAN_CACHE_DIR", (dir_ / "blocker" / "saycan").string());
  const Robot robot = Robot::load(profile_);
  expect_same_matrix(*robot.self_collision, sampled());
  EXPECT_FALSE(std::filesystem::exists(dir_ / "blocker" / "saycan"));
}

TEST(CacheDir, FollowsSaycanCacheDirThenXdgThenHome) {
  {
    const ScopedEnv own("SAYCAN_CACHE_DIR", "/somewhere/own");
    const ScopedEnv xdg("XDG_CACHE_HOME", "/somewhere/xdg");
    EXPECT_EQ(cache_dir(), "/somewhere/own");
  }
  const ScopedEnv own("SAYCAN_CACHE_DIR", std::nullopt);
  {
    const ScopedEnv xdg("XDG_CACHE_HOME", "/somewhere/xdg");
    EXPECT_EQ(cache_dir(), "/somewhere/xdg/saycan");
  }
  const ScopedEnv home("HOME", "/home/someone");
  {
    const ScopedEnv relative_xdg("XDG_CACHE_HOME", "relative/xdg");  // the spec says to ignore it
    EXPECT_EQ(cache_dir(), "/home/someone/.cache/saycan");
  }
  const ScopedEnv no_xdg("XDG_CACHE_HOME", std::nullopt);
  EXPECT_EQ(cache_dir(), "/home/someone/.cache/saycan");
  const ScopedEnv no_home("HOME", std::nullopt);
  EXPECT_EQ(cache_dir(), "");
}

}  // namespace
