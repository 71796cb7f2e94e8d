// The words of the skills plugged in for the benchmark, learned from their phrasings with the
// shipped model (planner/phrasing_adaptation.hpp): before, the model never says them; after, it
// says each after its own text where it can be done, and what it says for a built-in request
// stays as it was. The words file keeps them for this model only.
#include "lm/language_model.hpp"
#include "planner/learned_words.hpp"
#include "planner/phrasing_adaptation.hpp"
#include "planner/relevance.hpp"
#include "sim/kitchen.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"
#include "skills/skill_phrasings.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

using namespace saycan;
using saycan::test::shipped_robot;
using saycan::test::shipped_scene;

namespace {

class PluggedWords : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new skills::SkillRegistry;
    skills::register_builtin_skills(*registry_, shipped_scene());
    skills::load_plugin_directory(SAYCAN_BENCH_PLUGIN_DIR, *registry_, shipped_scene());
    std::vector<skills::SkillPhrasings> phrasings;
    for (const auto& file : skills::plugin_files(SAYCAN_BENCH_PLUGIN_DIR, ".phrasings")) {
      for (auto& p : skills::load_phrasings(file, *registry_)) phrasings.push_back(std::move(p));
    }
    sim::Kitchen kitchen(shipped_robot(), shipped_scene());
    start_ = new sim::SymbolicState(kitchen.symbolic());
    model_ = new lm::LanguageModel(lm::LanguageModel::load(SAYCAN_MODELS_DIR "/saycan-lm.gguf"));
    adaptation_ = new planner::PhrasingAdaptation(planner::adapt_to_phrasings(
        *model_, *registry_, shipped_scene(), phrasings, planner::varied_states(*start_, shipped_scene(), 240, 1)));
  }

  // p_LM of `skill` as the first step of `request`, the robot at `at` holding `held` (or nothing).
  static double p_lm(const lm::LanguageModel& model, const std::string& request, const std::string& at,
                     const std::string& held, const std::string& skill) {
    const auto texts = registry_->texts();
    planner::RelevanceScorer relevance(std::span(&model, 1), texts, planner::SkillLikelihood::among_skills);
    sim::SymbolicState s = *start_;
    s.robot_at = at;
    if (s.holding) s.objects.erase(*s.holding);
    s.holding.reset();
    if (!held.empty()) {
      s.holding = held;
      s.objects[held] = "gripper";
    }
    const auto p = *relevance.score({planner::scene_line(s), request, {}});
    return p[static_cast<std::size_t>(std::find(texts.begin(), texts.end(), skill) - texts.begin())];
  }

  static skills::SkillRegistry* registry_;
  static sim::SymbolicState* start_;
  static lm::LanguageModel* model_;
  static planner::PhrasingAdaptation* adaptation_;
};

skills::SkillRegistry* PluggedWords::registry_ = nullptr;
sim::SymbolicState* PluggedWords::start_ = nullptr;
lm::LanguageModel* PluggedWords::model_ = nullptr;
planner::PhrasingAdaptation* PluggedWords::adaptation_ = nullptr;

struct Case {
  std::string skill, at, held;
};
const std::vector<Case> kCases = {{"wipe the table", "table", "sponge"},
                                  {"wave to the user", "user", ""},
                                  {"shake the water bottle", "table", "water bottle"},
                                  {"weigh the orange", "far counter", "orange"},
                                  {"sweep the floor", "close counter", ""},
                                  {"empty the trash can", "trash can", ""}};

TEST_F(PluggedWords, TheModelSaysEachSkillAfterItsOwnTextOnlyOnceItLearnedItsWords) {
  EXPECT_LT(adaptation_->loss_after, adaptation_->loss_before);
  EXPECT_THAT(adaptation_->words, ::testing::Contains("▁wipe"));
  EXPECT_THAT(adaptation_->words, ::testing::Not(::testing::Contains("▁the")));  // a built-in skill's word
  lm::LanguageModel adapted = lm::LanguageModel::load(SAYCAN_MODELS_DIR "/saycan-lm.gguf");
  adapted.set_output_rows(adaptation_->rows);
  for (const auto& c : kCases) {
    SCOPED_TRACE(c.skill);
    EXPECT_LT(p_lm(*model_, c.skill, c.at, c.held, c.skill), 0.1);
    // Where it can be done at once; whether something else must come first is the shifts' to
    // say, which read only the request (the floor on bench/wild_plugged.jsonl holds the runs).
    EXPECT_GT(p_lm(adapted, c.skill, c.at, c.held, c.skill), 0.3);
  }
  // A request for a built-in skill is answered as before.
  EXPECT_NEAR(p_lm(adapted, "bring me the apple", "table", "", "find an apple"),
              p_lm(*model_, "bring me the apple", "table", "", "find an apple"), 0.05);
}

TEST_F(PluggedWords, TheWordsFileKeepsThemForThisModelOnly) {
  test::TempDir dir;
  const auto file = planner::words_file(dir.path(), SAYCAN_MODELS_DIR "/saycan-lm.gguf");
  EXPECT_EQ(file.filename(), "saycan-lm.words");
  planner::save_words(file, *model_, adaptation_->rows, {"wipe the table"});
  const auto loaded = planner::load_words(file, *model_);
  EXPECT_THAT(loaded.skills, ::testing::ElementsAre("wipe the table"));
  EXPECT_EQ(std::vector<lm::Token>(loaded.rows.tokens().begin(), loaded.rows.tokens().end()),
            std::vector<lm::Token>(adaptation_->rows.tokens().begin(), adaptation_->rows.tokens().end()));
  EXPECT_EQ(std::vector<float>(loaded.rows.rows().begin(), loaded.rows.rows().end()),
            std::vector<float>(adaptation_->rows.rows().begin(), adaptation_->rows.rows().end()));

  // Another model's digest, a cut file, and a row of the wrong width are refused by name.
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto refused = [&](const std::string& changed) {
    std::ofstream(file, std::ios::trunc) << changed;
    try {
      planner::load_words(file, *model_);
    } catch (const planner::WordsFileError& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  std::string other = text;
  other.replace(other.find("\"model_digest\":\"") + 16, 4, "0000");
  EXPECT_THAT(refused(other), ::testing::HasSubstr("was learned for another model"));
  EXPECT_THAT(refused(text.substr(0, text.size() / 2)), ::testing::HasSubstr("not JSON"));
  std::string narrow = text;
  narrow.replace(narrow.find("\"row\":[", narrow.find("\"words\":[")) + 7, 0, "1.0,");
  EXPECT_THAT(refused(narrow), ::testing::HasSubstr("a \"row\" of 512 numbers"));
}

}  // namespace
