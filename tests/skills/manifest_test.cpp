// Skill manifests: the example composes "throw away the coke can" and it runs end to end
// through the real skills; a failing step is named; every error in a manifest names the
// file and the line to fix, and a manifest with an error adds none of its skills.
#include "skills/builtin_skills.hpp"
#include "skills/composite_skill.hpp"
#include "skills/skill_manifest.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;
using saycan::test::TempDir;

namespace {

class Manifests : public ::testing::Test {
 protected:
  void SetUp() override {
    skills::register_builtin_skills(registry_, shipped_scene());
    kitchen_ = std::make_unique<sim::Kitchen>(shipped_robot(), shipped_scene());
  }

  // The error loading `text` as the manifest `file_` gives, which must leave the registry as it was.
  std::string error_of(const std::string& text) {
    const auto file = dir_.write("manifest.json", text);
    try {
      skills::load_manifest(file, registry_);
    } catch (const skills::ManifestError& e) {
      EXPECT_EQ(registry_.size(), 53u) << "a manifest with an error added skills";
      return e.what();
    }
    ADD_FAILURE() << "the manifest loaded:\n" << text;
    return "";
  }

  TempDir dir_;
  const std::string file_ = (dir_.path() / "manifest.json").string();
  skills::SkillRegistry registry_;
  std::unique_ptr<sim::Kitchen> kitchen_;
};

TEST_F(Manifests, TheExampleThrowsAwayTheCokeCan) {
  const auto file = std::filesystem::path(SAYCAN_PLUGIN_DIR) / "throw_away.json";
  ASSERT_EQ(skills::load_manifest(file, registry_), 1u);
  const auto* entry = registry_.entry("throw away the coke can");
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->origin, file.string());
  const auto& goal = entry->skill->goal();
  EXPECT_EQ(goal.family, "composite");
  ASSERT_TRUE(goal.object);
  EXPECT_EQ(goal.object->name, "coke can");
  EXPECT_EQ(goal.object->category, "drink");
  ASSERT_TRUE(goal.location);
  EXPECT_EQ(goal.location->name, "trash can");

  auto expected = kitchen_->symbolic();
  ASSERT_TRUE(entry->skill->apply_ideal(expected));
  EXPECT_EQ(expected.objects.at("coke can"), "trash can");
  const auto o = entry->skill->execute(*kitchen_);
  ASSERT_TRUE(o.ok) << o.reason;
  EXPECT_GT(o.duration, 0.0);
  EXPECT_EQ(kitchen_->place_of("coke can"), "trash can");
  EXPECT_EQ(kitchen_->symbolic().to_json(), expected.to_json());
}

TEST_F(Manifests, AFailingStepStopsTheSkillAndIsNamed) {
  dir_.write("m.json", R"({"skills": [{"text": "throw away the coke can",
    "steps": ["find a coke can", "pick up the coke can", "go to the trash can", "put down the coke can"]}]})");
  skills::load_manifest(dir_.path() / "m.json", registry_);
  for (const char* step : {"find a sponge", "pick up the sponge"})
    ASSERT_TRUE(registry_.at(step).execute(*kitchen_).ok) << step;

  const auto& skill = registry_.at("throw away the coke can");
  auto state = kitchen_->symbolic();
  const auto before = state;
  EXPECT_FALSE(skill.apply_ideal(state));
  EXPECT_EQ(state, before) << "an impossible composite changed the state";

  const auto o = skill.execute(*kitchen_);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "step 2 'pick up the coke can' failed: the gripper already holds the sponge");
  EXPECT_FALSE(o.refused) << "step 1 ran: the refusal of step 2 is not the composite's";
  EXPECT_EQ(kitchen_->robot_location(), "close counter") << "step 1 ran";
  EXPECT_EQ(kitchen_->place_of("coke can"), "close counter") << "nothing after step 2 ran";
}

TEST_F(Manifests, ACompositeRefusesWhenItsFirstStepRefuses) {
  dir_.write("m.json", R"({"skills": [{"text": "put the sponge on the table",
    "steps": ["put down the sponge", "go to the table"]}]})");
  skills::load_manifest(dir_.path() / "m.json", registry_);
  const auto o = registry_.at("put the sponge on the table").execute(*kitchen_);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.reason, "step 1 'put down the sponge' failed: the gripper holds nothing");
  EXPECT_TRUE(o.refused) << "nothing ran before the refusal: the same state refuses again";
}

TEST_F(Manifests, StepsMayBeSkillsOfTheSameManifestDeclaredLater) {
  dir_.write("m.json", R"({"skills": [
    {"text": "tidy the coke can", "steps": ["fetch the coke can", "go to the trash can", "put down the coke can"]},
    {"text": "fetch the coke can", "steps": ["find a coke can", "pick up the coke can"]}
  ]})");
  ASSERT_EQ(skills::load_manifest(dir_.path() / "m.json", registry_), 2u);
  const auto& tidy = dynamic_cast<const skills::CompositeSkill&>(registry_.at("tidy the coke can"));
  EXPECT_EQ(tidy.steps().front().get(), registry_.find("fetch the coke can"));
  const auto o = tidy.execute(*kitchen_);
  ASSERT_TRUE(o.ok) << o.reason;
  EXPECT_EQ(kitchen_->place_of("coke can"), "trash can");
}

TEST_F(Manifests, AnUnknownStepNamesTheLineAndTheSkill) {
  const auto error = error_of(R"({"skills": [
  {
    "text": "throw away the coke can",
    "steps": ["fnid a coke can", "pick up the coke can", "go to the trash can", "put down the coke can"]
  }
]})");
  EXPECT_EQ(error, file_ + ":4: unknown skill 'fnid a coke can' in \"throw away the coke can\"");
}

TEST_F(Manifests, AStepOnItsOwnLineIsFoundThere) {
  const auto error = error_of(R"({"skills": [
  {"text": "a", "steps": [
    "find a coke can",
    "pick up the coke can",
    "go to teh trash can"
  ]}
]})");
  EXPECT_EQ(error, file_ + ":5: unknown skill 'go to teh trash can' in \"a\"");
}

TEST_F(Manifests, ATextDeclaredTwiceIsAnError) {
  const auto error = error_of(R"({"skills": [
  {"text": "tidy up", "steps": ["done"]},
  {"text": "tidy up", "steps": ["done"]}
]})");
  EXPECT_EQ(error, file_ + ":3: skill \"tidy up\" is declared twice (first as skills[0])");
}

TEST_F(Manifests, ATextThatIsAlreadyRegisteredIsAnError) {
  const auto error = error_of(R"({"skills": [
  {"text": "first", "steps": ["done"]},
  {"text": "go to the table", "steps": ["go to the user", "go to the table"]}
]})");
  EXPECT_EQ(error, file_ + ":3: skill \"go to the table\" is already registered (built-in)");
}

TEST_F(Manifests, ASkillThatRefersToItselfIsAnError) {
  const auto error = error_of(R"({"skills": [
  {"text": "pace", "steps": ["go to the table", "go to the user"]},
  {"text": "spin", "steps": ["go to the table", "spin"]}
]})");
  EXPECT_EQ(error, file_ + ":3: skill \"spin\" refers to itself");
}

TEST_F(Manifests, ACycleThroughOtherSkillsIsAnError) {
  const auto error = error_of(R"({"skills": [
  {"text": "a", "steps": ["b"]},
  {"text": "b", "steps": ["done", "c"]},
  {"text": "c", "steps": ["a"]}
]})");
  EXPECT_EQ(error, file_ + ":4: skill \"a\" refers to itself through \"b\" -> \"c\"");
}

TEST_F(Manifests, InvalidJsonNamesTheLine) {
  const auto error = error_of(R"({"skills": [
  {"text": "a", "steps": ["done"]},
  {"text": "b" "steps": ["done"]}
]})");
  EXPECT_EQ(error.rfind(file_ + ":3: invalid JSON: syntax error", 0), 0u) << error;
  EXPECT_EQ(error.find("json.exception"), std::string::npos) << error;
}

TEST_F(Manifests, AMalformedManifestNamesTheLineAndTheEntry) {
  EXPECT_EQ(error_of("[]"), file_ + ":1: expected an object {\"skills\": [...]}");
  EXPECT_EQ(error_of("{\n  \"skill\": []\n}"), file_ + ":2: unknown key 'skill' (a manifest has only \"skills\")");
  EXPECT_EQ(error_of("{\"skills\": [\n  {\"text\": \"a\"}\n]}"), file_ + ":2: skills[0]: missing \"steps\"");
  EXPECT_EQ(error_of("{\"skills\": [\n  {\"text\": \"a\",\n   \"steps\": []}\n]}"),
            file_ + ":3: skills[0].steps must be a non-empty array of skill texts");
  EXPECT_EQ(error_of("{\"skills\": [{\"text\": \"a\", \"steps\": [\"done\",\n 7]}]}"),
            file_ + ":2: skills[0].steps[1] must be a skill text");
  EXPECT_EQ(error_of("{\"skills\": [{\"text\": \"\", \"steps\": [\"done\"]}]}"),
            file_ + ":1: skills[0].text must be a non-empty string");
  EXPECT_EQ(error_of("{\"skills\": [{\"text\": \"a\", \"steps\": [\"done\"], \"cost\": 3}]}"),
            file_ + ":1: skills[0]: unknown key 'cost' (known: text, steps)");
}

TEST_F(Manifests, AnUnreadableManifestIsAnError) {
  EXPECT_THROW(skills::load_manifest(dir_.path() / "none.json", registry_), skills::ManifestError);
}

}  // namespace
