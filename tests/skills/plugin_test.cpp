// Skill plugins: the example wipe_table plugin loads and wipes the table through planned
// motions; plugins that are broken in each way a plugin can be are skipped with an error that
// names them, leave none of their skills behind, and do not keep the good one from loading.
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"
#include "skills/skill_plugin.h"
#include "support/shipped_kitchen.hpp"
#include "support/skill_run.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;
using saycan::test::TempDir;
namespace fs = std::filesystem;

namespace {

const fs::path kPluginDir = SAYCAN_PLUGIN_DIR;
const fs::path kTestPluginDir = SAYCAN_TEST_PLUGIN_DIR;

// Longer than an ELF header, so that the loader reads it and finds it is not one.
void write_garbage(const TempDir& dir, const std::string& name) {
  std::string text;
  for (int i = 0; i < 8; ++i) text += "these bytes are not a shared library\n";
  dir.write(name, text);
}

class Plugins : public ::testing::Test {
 protected:
  void SetUp() override {
    skills::register_builtin_skills(registry_, shipped_scene());
    kitchen_ = std::make_unique<sim::Kitchen>(shipped_robot(), shipped_scene());
  }

  skills::PluginLoadReport load(const fs::path& dir) {
    return skills::load_plugin_directory(dir, registry_, shipped_scene());
  }

  skills::SkillOutcome run(const std::string& text) { return test::run_skill(registry_, *kitchen_, text); }

  skills::SkillRegistry registry_;
  std::unique_ptr<sim::Kitchen> kitchen_;
};

TEST_F(Plugins, TheBuildPluginDirectoryAddsWipeTheTableAndTheManifest) {
  const auto report = load(kPluginDir);
  EXPECT_TRUE(report.skipped.empty()) << report.skipped.front().error;
  ASSERT_EQ(report.loaded.size(), 2u);
  EXPECT_EQ(report.loaded[0].file.filename(), "wipe_table.so");
  EXPECT_EQ(report.loaded[0].skills, 1u);
  EXPECT_EQ(report.loaded[1].file.filename(), "throw_away.json");
  EXPECT_EQ(registry_.size(), 55u);

  const auto* wipe = registry_.entry("wipe the table");
  ASSERT_NE(wipe, nullptr);
  EXPECT_EQ(wipe->origin, (kPluginDir / "wipe_table.so").string());
  EXPECT_EQ(wipe->skill->family(), "wipe");
  EXPECT_FALSE(wipe->skill->goal().object);
  ASSERT_TRUE(wipe->skill->goal().location);
  EXPECT_EQ(wipe->skill->goal().location->name, "table");
  EXPECT_EQ(wipe->skill->goal().location->kind, "table");
}

TEST_F(Plugins, WipesTheTableWithTheSpongeInHand) {
  load(kPluginDir);
  for (const char* step : {"find a sponge", "pick up the sponge", "go to the table"}) {
    const auto o = run(step);
    ASSERT_TRUE(o.ok) << step << ": " << o.reason;
  }
  const auto before = kitchen_->symbolic();
  const double clock = kitchen_->sim().clock();
  const auto o = run("wipe the table");
  ASSERT_TRUE(o.ok) << o.reason;
  // Several strokes, each a descent, a sweep and a lift, then the tuck: seconds of motion.
  EXPECT_GT(o.duration, 3.0);
  EXPECT_DOUBLE_EQ(o.duration, kitchen_->sim().clock() - clock);
  EXPECT_EQ(kitchen_->symbolic(), before);
  // With the sponge still in hand, the arm ends in its carry pose, like after a pick.
  const auto& arm = *shipped_robot().arm;
  EXPECT_LT((arm.extract(kitchen_->sim().state().q) - shipped_robot().arm_pose("carry")).cwiseAbs().maxCoeff(), 1e-6);
}

TEST_F(Plugins, WipeNeedsTheSpongeInTheGripper) {
  load(kPluginDir);
  ASSERT_TRUE(run("go to the table").ok);
  const auto o = run("wipe the table");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the gripper must hold the sponge");
  EXPECT_TRUE(o.refused);

  ASSERT_TRUE(run("find an apple").ok);
  ASSERT_TRUE(run("pick up the apple").ok);
  ASSERT_TRUE(run("go to the table").ok);
  EXPECT_EQ(run("wipe the table").reason, "the gripper must hold the sponge");
}

TEST_F(Plugins, WipeNeedsTheRobotAtTheTable) {
  load(kPluginDir);
  ASSERT_TRUE(run("find a sponge").ok);
  ASSERT_TRUE(run("pick up the sponge").ok);
  const auto before = kitchen_->symbolic();
  const auto o = run("wipe the table");
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "the robot must be at the table (it is at the close counter)");
  EXPECT_EQ(kitchen_->symbolic(), before);
}

TEST_F(Plugins, WipeIsIdeallyPossibleOnlyWithTheSpongeAtTheTable) {
  load(kPluginDir);
  const auto& wipe = registry_.at("wipe the table");
  auto state = kitchen_->symbolic();
  state.robot_at = "table";
  EXPECT_FALSE(wipe.apply_ideal(state));
  state.holding = "sponge";
  state.objects["sponge"] = "gripper";
  const auto before = state;
  EXPECT_TRUE(wipe.apply_ideal(state));
  EXPECT_EQ(state, before);
  state.robot_at = "user";
  EXPECT_FALSE(wipe.apply_ideal(state));
}

TEST_F(Plugins, APluginSkillOutlivesTheRegistryThatLoadedIt) {
  std::shared_ptr<const skills::Skill> wipe;
  {
    skills::SkillRegistry registry;
    skills::load_plugin(kPluginDir / "wipe_table.so", registry, shipped_scene());
    wipe = registry.entry("wipe the table")->skill;
  }
  EXPECT_EQ(wipe->text(), "wipe the table");
  EXPECT_EQ(wipe->execute(*kitchen_).reason, "the gripper must hold the sponge");
}

TEST_F(Plugins, BrokenPluginsAreSkippedWithTheirReasonAndTheGoodOneStillLoads) {
  TempDir dir;
  fs::copy_file(kPluginDir / "wipe_table.so", dir.path() / "wipe_table.so");
  for (const char* broken :
       {"missing_entry.so", "wrong_abi.so", "throwing_entry.so", "failing_entry.so", "duplicate_text.so"}) {
    fs::copy_file(kTestPluginDir / broken, dir.path() / broken);
  }
  write_garbage(dir, "garbage.so");

  const auto report = load(dir.path());
  ASSERT_EQ(report.loaded.size(), 1u);
  EXPECT_EQ(report.loaded[0].file, dir.path() / "wipe_table.so");
  EXPECT_EQ(report.loaded[0].skills, 1u);
  EXPECT_NE(registry_.find("wipe the table"), nullptr);

  const std::vector<std::pair<std::string, std::string>> expected = {
      // sorted by name, as they are loaded
      {"duplicate_text.so", "registers 'go to the table', which is already registered (built-in)"},
      {"failing_entry.so", "saycan_register_skills returned 3"},
      {"garbage.so", "cannot be loaded: "},
      {"missing_entry.so", "does not export saycan_register_skills"},
      {"throwing_entry.so", "saycan_register_skills threw: the plugin's calibration file is missing"},
      {"wrong_abi.so", "was built for skill plugin ABI " + std::to_string(SAYCAN_SKILL_PLUGIN_ABI + 41) +
                           ", this saycan has ABI " + std::to_string(SAYCAN_SKILL_PLUGIN_ABI)},
  };
  ASSERT_EQ(report.skipped.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& [file, reason] = expected[i];
    EXPECT_EQ(report.skipped[i].file, dir.path() / file);
    EXPECT_EQ(report.skipped[i].error.rfind((dir.path() / file).string() + ": " + reason, 0), 0u)
        << report.skipped[i].error;
  }
  // All or nothing: what the failing plugins added before they failed is gone.
  for (const char* text : {"skill before the duplicate", "skill before the failure", "skill before the throw",
                           "skill from the wrong abi"}) {
    EXPECT_EQ(registry_.find(text), nullptr) << text;
  }
  EXPECT_EQ(registry_.size(), 54u);
}

TEST_F(Plugins, ANonElfFileSaysWhyItCannotBeLoaded) {
  TempDir dir;
  write_garbage(dir, "notes.so");
  try {
    skills::load_plugin(dir.path() / "notes.so", registry_, shipped_scene());
    FAIL() << "a text file loaded as a plugin";
  } catch (const skills::PluginError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind((dir.path() / "notes.so").string() + ": cannot be loaded: ", 0), 0u) << what;
    EXPECT_NE(what.find("ELF"), std::string::npos) << what;
  }
}

TEST_F(Plugins, AManifestComposesAPluginSkill) {
  TempDir dir;
  fs::copy_file(kPluginDir / "wipe_table.so", dir.path() / "wipe_table.so");
  dir.write("clean.json", R"({"skills": [{"text": "clean the table",
    "steps": ["find a sponge", "pick up the sponge", "go to the table", "wipe the table"]}]})");
  const auto report = load(dir.path());
  EXPECT_TRUE(report.skipped.empty()) << report.skipped.front().error;
  const auto o = run("clean the table");
  EXPECT_TRUE(o.ok) << o.reason;
  EXPECT_EQ(registry_.entry("clean the table")->origin, (dir.path() / "clean.json").string());
}

TEST_F(Plugins, AMissingDirectoryIsAnError) {
  EXPECT_THROW(load(kPluginDir / "no such directory"), std::runtime_error);
}

}  // namespace
