// Manifests are read within limits: a chain of 30,000 composites (which overflowed the stack)
// and a DAG whose skills double at each of 60 levels are refused at once, naming the limit;
// line tracking is linear (an 800 KB manifest took 20 s); arrays nested 10^5 deep (30 s or
// more) are refused by the JSON depth limit; a FIFO is refused without blocking.
#include "skills/builtin_skills.hpp"
#include "skills/composite_skill.hpp"
#include "skills/skill_manifest.hpp"
#include "support/fifo.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

using namespace saycan;
using saycan::test::Fifo;
using saycan::test::seconds_since;
using saycan::test::shipped_scene;
using saycan::test::TempDir;

namespace {

class ManifestLimits : public ::testing::Test {
 protected:
  void SetUp() override { skills::register_builtin_skills(registry_, shipped_scene()); }

  std::string error_of(const std::filesystem::path& file) {
    const std::size_t before = registry_.size();
    try {
      skills::load_manifest(file, registry_);
    } catch (const skills::ManifestError& e) {
      EXPECT_EQ(registry_.size(), before) << "a manifest with an error added skills";
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << "does not name the file: " << e.what();
      return e.what();
    }
    ADD_FAILURE() << "the manifest loaded";
    return "";
  }

  // Skills "level 0" .. "level N-1": level 0 runs done `fan_out` times, each level above runs
  // the one below `fan_out` times.
  std::filesystem::path levels(std::size_t n, std::size_t fan_out) {
    std::string text = "{\"skills\": [\n";
    for (std::size_t i = 0; i < n; ++i) {
      text += std::string(i ? ",\n" : "") + "{\"text\": \"level " + std::to_string(i) + "\", \"steps\": [";
      for (std::size_t k = 0; k < fan_out; ++k)
        text += std::string(k ? ", " : "") + "\"" + (i ? "level " + std::to_string(i - 1) : "done") + "\"";
      text += "]}";
    }
    return dir_.write("levels.json", text + "\n]}\n");
  }

  TempDir dir_;
  skills::SkillRegistry registry_;
};

TEST_F(ManifestLimits, AChainOf30000CompositesIsRefusedNamingTheDepthLimit) {
  // Each link names the next, so that the walk from the first goes all the way down.
  std::string text = "{\"skills\": [\n";
  const int n = 30000;
  for (int i = 0; i < n; ++i) {
    text += "{\"text\": \"link " + std::to_string(i) + "\", \"steps\": [\"" +
            (i + 1 < n ? "link " + std::to_string(i + 1) : "done") + "\"]},\n";
  }
  text.erase(text.size() - 2);
  const auto file = dir_.write("chain.json", text + "\n]}\n");
  const auto start = std::chrono::steady_clock::now();
  const std::string why = error_of(file);
  EXPECT_NE(why.find("\"link 29967\" nests composite skills more than 32 deep (the limit for a manifest)"),
            std::string::npos)
      << why;
  EXPECT_LT(seconds_since(start), 10.0);
}

TEST_F(ManifestLimits, ADagThatDoublesAtEachOf60LevelsIsRefusedNamingTheExpansionLimit) {
  const auto file = levels(60, 2);
  const auto start = std::chrono::steady_clock::now();
  const std::string why = error_of(file);
  // Level 8 runs 2^9 = 512 steps, level 9 1024.
  EXPECT_NE(why.find("\"level 9\" expands to more than 1000 steps"), std::string::npos) << why;
  EXPECT_NE(why.find("levels.json:11:"), std::string::npos) << why;
  EXPECT_LT(seconds_since(start), 2.0);
}

TEST_F(ManifestLimits, SharedStepsWithinTheLimitsLoadAndCountEachRun) {
  ASSERT_EQ(skills::load_manifest(levels(9, 2), registry_), 9u);
  const auto* top = dynamic_cast<const skills::CompositeSkill*>(registry_.find("level 8"));
  ASSERT_NE(top, nullptr);
  EXPECT_EQ(top->expanded_steps(), 512u);
  EXPECT_EQ(top->depth(), 9u);
}

TEST_F(ManifestLimits, LinesAreTrackedInLinearTime) {
  // About 800 KB, one skill a line, with an unknown step on the last: 20 s before, when each
  // value's line was counted from the start of the text.
  std::string text = "{\"skills\": [\n";
  const int n = 20000;
  for (int i = 0; i < n; ++i)
    text += "{\"text\": \"composite " + std::to_string(i) + "\", \"steps\": [\"done\", \"done\"]},\n";
  text += "{\"text\": \"the last\", \"steps\": [\"fnid a coke can\"]}\n]}\n";
  ASSERT_GT(text.size(), 800000u);
  const auto file = dir_.write("long.json", text);
  const auto start = std::chrono::steady_clock::now();
  const std::string why = error_of(file);
  EXPECT_NE(why.find("long.json:" + std::to_string(n + 2) + ": unknown skill 'fnid a coke can'"), std::string::npos)
      << why;
  EXPECT_LT(seconds_since(start), 10.0);
}

TEST_F(ManifestLimits, ArraysNested100000DeepAreRefusedNamingTheJsonLimit) {
  const auto file =
      dir_.write("deep.json", "{\"skills\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
  const auto start = std::chrono::steady_clock::now();
  const std::string why = error_of(file);
  EXPECT_NE(why.find("nested more than 64 deep (the limit for JSON)"), std::string::npos) << why;
  EXPECT_LT(seconds_since(start), 5.0);
}

TEST_F(ManifestLimits, AFifoIsRefusedWithoutBlocking) {
  const Fifo fifo(dir_ / "manifest.json");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(error_of(fifo.path()).find("a FIFO, not a regular file"), std::string::npos);
  EXPECT_LT(seconds_since(start), 3.0);
}

}  // namespace
