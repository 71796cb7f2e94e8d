#include "planner/prompt.hpp"
#include "skills/builtin_skills.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>

namespace saycan::planner {
namespace {

TEST(Prompt, DialogueIsOneHumanLineAndOneRobotLineEndingInDone) {
  const Dialogue d{"",
                   "bring me a snack",
                   {{"find a kettle chips"}, {"pick up the kettle chips", true}, {"pick up the kettle chips"}}};
  EXPECT_EQ(
      dialogue_text(d),
      "Human: bring me a snack\n"
      "Robot: 1. find a kettle chips, 2. pick up the kettle chips (failed), 3. pick up the kettle chips, 4. done.\n");
  EXPECT_EQ(dialogue_text({"Scene: at the table, holding nothing, drawer closed.", "done already", {}}),
            "Scene: at the table, holding nothing, drawer closed.\nHuman: done already\nRobot: 1. done.\n");
}

TEST(Prompt, SceneLineSaysWhereTheRobotIsWhatItHoldsAndTheDrawer) {
  sim::SymbolicState s;
  s.robot_at = "table";
  s.holding = "apple";
  s.drawers_open = {{"drawer", false}};
  s.objects = {{"apple", "gripper"}, {"sponge", "drawer"}, {"coke can", "drawer"}, {"lime", "table"}};
  EXPECT_EQ(
      scene_line(s),
      "Scene: at the table, holding the apple, drawer closed, the coke can in the drawer, the sponge in the drawer.");
  s.robot_at.reset();
  s.holding.reset();
  s.drawers_open["drawer"] = true;
  s.objects = {{"lime", "table"}};
  EXPECT_EQ(scene_line(s), "Scene: holding nothing, drawer open.");
}

TEST(Prompt, StepPromptEndsInTheNumberOfTheStepToChoose) {
  EXPECT_EQ(step_prompt("HEADER\n\n", {"", "bring me a snack", {}}), "HEADER\n\nHuman: bring me a snack\nRobot: 1.");
  const Dialogue so_far{"Scene: at the user, holding nothing, drawer closed.",
                        "bring me a snack",
                        {{"find a kettle chips"}, {"pick up the kettle chips", true}}};
  EXPECT_EQ(step_prompt("", so_far),
            "Scene: at the user, holding nothing, drawer closed.\n"
            "Human: bring me a snack\nRobot: 1. find a kettle chips, 2. pick up the kettle chips (failed), 3.");
  EXPECT_EQ(candidate_text("pick up the kettle chips"), " pick up the kettle chips");
}

TEST(Prompt, HeaderIsDialoguesEachFollowedByABlankLine) {
  const std::string& header = few_shot_header();
  std::string expected;
  for (const auto& d : few_shot_dialogues()) expected += dialogue_text(d) + "\n";
  EXPECT_EQ(header, expected);
  EXPECT_GE(few_shot_dialogues().size(), 2u);
  EXPECT_EQ(header.substr(header.size() - 3), ".\n\n");
  // A prompt continues the header as one more dialogue of the same form.
  EXPECT_EQ(step_prompt(header, {"", "x", {}}).substr(header.size()), "Human: x\nRobot: 1.");
}

TEST(Prompt, HeaderIsTheOneTheShippedModelWasTrainedWith) {
  std::ifstream in(SAYCAN_MODELS_DIR "/../tools/lm/header.txt", std::ios::binary);
  ASSERT_TRUE(in) << "tools/lm/header.txt";
  const std::string trained((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(few_shot_header(), trained);
}

TEST(Prompt, HeaderUsesOnlyTheKitchensSkillTexts) {
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, test::shipped_scene());
  bool shows_a_failure = false;
  for (const auto& d : few_shot_dialogues()) {
    for (const auto& step : d.steps) {
      EXPECT_NE(registry.find(step.skill), nullptr) << step.skill;
      EXPECT_NE(step.skill, "done") << "done ends every dialogue by itself";
      shows_a_failure = shows_a_failure || step.failed;
    }
  }
  EXPECT_TRUE(shows_a_failure) << "one example shows what follows a failed step";
}

TEST(Prompt, HeaderHoldsNoBenchmarkInstruction) {
  for (const char* file : {SAYCAN_BENCH_DIR "/instructions.jsonl", SAYCAN_BENCH_DIR "/paraphrases.jsonl",
                           SAYCAN_BENCH_DIR "/wild.jsonl"}) {
    std::ifstream in(file);
    if (!in) GTEST_SKIP() << file << " is not there";
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      const std::string instruction = nlohmann::json::parse(line).at("instruction").get<std::string>();
      for (const auto& d : few_shot_dialogues()) EXPECT_NE(d.instruction, instruction) << file;
      ++lines;
    }
    EXPECT_GT(lines, 0u) << file;
  }
}

}  // namespace
}  // namespace saycan::planner
