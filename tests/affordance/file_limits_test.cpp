// The affordance files are read within limits: a 1 GB file is judged by its first bytes and
// never read whole (it was, before its magic was checked), a file past the cap is refused
// naming the limit, and a FIFO is refused without blocking.
#include "affordance/learned_skill.hpp"
#include "affordance/model_file.hpp"
#include "affordance/rollout_file.hpp"
#include "support/fifo.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <fstream>

using namespace saycan::affordance;
using saycan::test::Fifo;
using saycan::test::seconds_since;
using saycan::test::TempDir;

namespace {

constexpr std::uintmax_t kGigabyte = std::uintmax_t{1} << 30;

long peak_resident_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// A sparse file of `size` bytes that starts with `start`.
std::filesystem::path sparse_file(const TempDir& dir, const std::string& name, const std::string& start,
                                  std::uintmax_t size) {
  const auto file = dir.write(name, start);
  std::filesystem::resize_file(file, size);
  return file;
}

template <class Read> std::string error_of(Read read) {
  try {
    read();
  } catch (const AffordanceFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "read without error";
  return "";
}

TEST(AffordanceFileLimits, AGigabyteFileOfAnotherKindIsRefusedByItsFirstBytes) {
  TempDir dir;
  const auto file = sparse_file(dir, "big.uvfa", "GGUF not a model", kGigabyte);
  const long peak_before = peak_resident_kib();
  const std::string why = error_of([&] { read_model_file(file); });
  EXPECT_NE(why.find("not a saycan affordance model"), std::string::npos) << why;
  // Read whole, it would have raised the peak by a gigabyte.
  EXPECT_LT(peak_resident_kib() - peak_before, 256 * 1024);
}

TEST(AffordanceFileLimits, AModelFilePastTheCapIsRefusedNamingTheLimit) {
  TempDir dir;
  const auto file = sparse_file(dir, "big.uvfa", std::string(kModelFileMagic), kGigabyte);
  const long peak_before = peak_resident_kib();
  const std::string why = error_of([&] { read_model_file(file); });
  EXPECT_NE(why.find(file.string() + ": holds more than 64 MiB, the limit for an affordance model"), std::string::npos)
      << why;
  EXPECT_LT(peak_resident_kib() - peak_before, 256 * 1024);
}

TEST(AffordanceFileLimits, ARolloutFilePastTheCapIsRefusedNamingTheLimit) {
  TempDir dir;
  const auto file = sparse_file(dir, "big.bin", std::string(kRolloutFileMagic), 2 * kGigabyte);
  const std::string why = error_of([&] { RolloutReader reader(file); });
  EXPECT_NE(why.find("holds more than 1 GiB, the limit for a rollout file"), std::string::npos) << why;
}

TEST(AffordanceFileLimits, FifosAreRefusedWithoutBlocking) {
  TempDir dir;
  const Fifo model(dir / "model.uvfa"), rollouts(dir / "rollouts.bin");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(error_of([&] { read_model_file(model.path()); }).find("a FIFO, not a regular file"), std::string::npos);
  EXPECT_NE(error_of([&] { RolloutReader reader(rollouts.path()); }).find("a FIFO, not a regular file"),
            std::string::npos);
  EXPECT_LT(seconds_since(start), 3.0);
}

TEST(AffordanceFileLimits, ALayoutAndMetadataNested100000DeepAreRefusedWithoutRecursingThroughThem) {
  // Comparing the layouts printed the file's, and adding an embedding dumped the metadata,
  // both recursing once per level.
  TempDir dir;
  const std::string deep = "{\"state\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  const UvfaModel model(
      UvfaShape{.state_dim = 3, .goal_dim = 2, .state_hidden = {4}, .goal_hidden = {}, .embedding = 2}, 1);
  const auto file = dir / "deep.uvfa";
  save_model(file, model, deep, deep);
  const std::string why = error_of([&] { load_model(file, R"({"state": 1, "goal": 2})"); });
  EXPECT_NE(why.find("feature layout mismatch"), std::string::npos) << why;
  const ModelFile read = read_model_file(file);
  EXPECT_TRUE(learned_embeddings(read.metadata).empty());
  EXPECT_EQ(with_learned_embedding(read.metadata, "wipe the table", Eigen::VectorXf::Zero(2)),
            R"({"learned_goal_embeddings":{"wipe the table":[0.0,0.0]}})");
}

}  // namespace
