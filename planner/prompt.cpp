#include "planner/prompt.hpp"

namespace saycan::planner {
namespace {

// Everything of a dialogue up to and including its last step's comma.
std::string opening(const Dialogue& d) {
  std::string out = d.scene.empty() ? "" : d.scene + "\n";
  out.append("Human: ").append(d.instruction).append("\nRobot:");
  for (std::size_t i = 0; i < d.steps.size(); ++i) {
    out.append(" ").append(std::to_string(i + 1)).append(". ").append(d.steps[i].skill).append(d.steps[i].failed ? " (failed)," : ",");
  }
  return out;
}

}  // namespace

std::string scene_line(const sim::SymbolicState& state) {
  std::string out = "Scene: ";
  if (state.robot_at) out += "at the " + *state.robot_at + ", ";
  out += state.holding ? "holding the " + *state.holding : "holding nothing";
  for (const auto& [drawer, open] : state.drawers_open) out += ", " + drawer + (open ? " open" : " closed");
  for (const auto& [drawer, open] : state.drawers_open) {
    for (const auto& [object, place] : state.objects) {
      if (place == drawer) out += ", the " + object + " in the " + drawer;
    }
  }
  return out + ".";
}

std::string dialogue_text(const Dialogue& dialogue) {
  return opening(dialogue) + " " + std::to_string(dialogue.steps.size() + 1) + ". done.\n";
}

const std::vector<Dialogue>& few_shot_dialogues() {
  // One of each shape a plan takes: carrying to a place, something already in hand, a failed
  // grasp tried again, the drawer. Kept apart from the benchmark's instructions (a test checks).
  static const std::vector<Dialogue> dialogues = {
      {"Scene: at the close counter, holding nothing, drawer closed.",
       "leave the rice chips over at the far counter",
       {{"find a rice chips"}, {"pick up the rice chips"}, {"go to the far counter"}, {"put down the rice chips"}}},
      {"Scene: at the table, holding the pepsi can, drawer closed.",
       "this one goes in the trash can",
       {{"go to the trash can"}, {"put down the pepsi can"}}},
      {"", "my lime, please",
       {{"find a lime"}, {"pick up the lime", true}, {"pick up the lime"}, {"go to the user"}, {"put down the lime"}}},
      {"Scene: at the table, holding nothing, drawer closed, the 7up can in the drawer.",
       "the 7up can is in the drawer, set it on the table",
       {{"go to the close counter"}, {"open the drawer"}, {"find a 7up can"}, {"pick up the 7up can"}, {"go to the table"},
        {"put down the 7up can"}}},
  };
  return dialogues;
}

const std::string& few_shot_header() {
  static const std::string header = [] {
    std::string out;
    for (const auto& d : few_shot_dialogues()) out += dialogue_text(d) + "\n";
    return out;
  }();
  return header;
}

std::string step_prompt(std::string_view header, const Dialogue& so_far) {
  return std::string(header) + opening(so_far) + " " + std::to_string(so_far.steps.size() + 1) + ".";
}

}  // namespace saycan::planner
