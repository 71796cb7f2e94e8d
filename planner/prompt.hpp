// The text the language model continues, in the dialogue form the shipped model was trained
// on (byte for byte):
//
//   Scene: at the table, holding nothing, drawer closed.
//   Human: bring me a snack
//   Robot: 1. find a kettle chips, 2. pick up the kettle chips (failed), 3. pick up the kettle chips, ...
//
// The Scene line, optional, says what the robot knew when the request came: where it stood,
// what it held, the drawer and what lay in it; where the other objects are is for the
// affordance model and the executed steps to find out. A few worked dialogues (the few-shot
// header, none from the benchmark) come first, each followed by a blank line; then the
// request and the steps so far, ending in the number of the step to choose. Each candidate
// skill is scored as the text that follows: " " + skill.
#pragma once

#include "sim/symbolic_state.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace saycan::planner {

struct WrittenStep {
  std::string skill;
  bool failed = false;  // written "<skill> (failed)"
};

struct Dialogue {
  std::string scene;  // the whole Scene line without its line break, or empty for none
  std::string instruction;
  std::vector<WrittenStep> steps;  // before "done", which ends every finished dialogue
};

// "Scene: at the table, holding the apple, drawer closed, the sponge in the drawer."
std::string scene_line(const sim::SymbolicState& state);

// "[Scene: ...\n]Human: <instruction>\nRobot: 1. <step>, ..., <n>. done.\n"
std::string dialogue_text(const Dialogue& dialogue);

// The worked examples, written with the canonical skill texts of the default kitchen: the
// header of the shipped model's training (tools/lm/header.txt).
const std::vector<Dialogue>& few_shot_dialogues();
// Their dialogues, each followed by a blank line.
const std::string& few_shot_header();

// header + "[Scene: ...\n]Human: <instruction>\nRobot:" + " <i>. <step>," per step so far + " <k>."
std::string step_prompt(std::string_view header, const Dialogue& so_far);

// What follows the prompt when the model chooses `skill`.
inline std::string candidate_text(std::string_view skill) { return std::string(" ").append(skill); }

}  // namespace saycan::planner
