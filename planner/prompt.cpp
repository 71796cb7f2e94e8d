#include "planner/prompt.hpp"

namespace saycan::planner {
namespace {

// Everything of a dialogue up to and including its last step's comma.
std::string opening(const Dialogue& d) {
  std::string out = d.scene.empty() ? "" : d.scene + "\n";
  out.append("Human: ").append(d.instruction).append("\nRobot:");
  for (std::size_t i = 0; i < d.steps.size(); ++i) {
    out.append(" ")
        .append(std::to_string(i + 1))
        .append(". ")
        .append(d.steps[i].skill)
        .append(d.steps[i].failed ? " (failed)," : ",");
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
  // The header the shipped model was trained with (tools/lm/header.txt, which a test holds this
  // to): something in hand that the request is not about, the drawer, a failed grasp tried again.
  // Short, because the model's context is: the header and a long run's history must fit in it.
  static const std::vector<Dialogue> dialogues = {
      {"Scene: at the table, holding the rice chips, drawer closed.",
       "stash it in the drawer",
       {{"put down the rice chips"},
        {"go to the close counter"},
        {"open the drawer"},
        {"find a rice chips"},
        {"pick up the rice chips"},
        {"go to the close counter"},
        {"put down the rice chips"}}},
      {"Scene: at the close counter, holding nothing, drawer closed.",
       "fetch me the lime, thanks",
       {{"find a lime"}, {"pick up the lime", true}, {"pick up the lime"}, {"go to the user"}, {"put down the lime"}}},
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
