// saycan run: the planner in-process, on the simulated kitchen, printing each step's table.
#include "bench/statistics.hpp"
#include "cli/cli.hpp"
#include "cli/planner_loading.hpp"
#include "cli/world_loading.hpp"
#include "planner/planner.hpp"
#include "planner/run_html.hpp"
#include "planner/run_json.hpp"
#include "planner/step_text.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace saycan::cli {
namespace {

std::string state_summary(const sim::SymbolicState& state) {
  std::string out =
      "robot at " + state.robot_at.value_or("no location") + ", holding " + state.holding.value_or("nothing");
  for (const auto& [drawer, open] : state.drawers_open) out += ", " + drawer + " " + (open ? "open" : "closed");
  return out;
}

// Where the objects ended that the run moved.
std::string moved_objects(const sim::SymbolicState& before, const sim::SymbolicState& after) {
  std::string out;
  for (const auto& [name, place] : after.objects) {
    const auto it = before.objects.find(name);
    if (it != before.objects.end() && it->second != place)
      out += (out.empty() ? "" : ", ") + name + ": " + it->second + " -> " + place;
  }
  return out.empty() ? "no object moved" : out;
}

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("give one instruction, quoted, e.g. \"bring me a snack\"");
  const auto began = std::chrono::steady_clock::now();
  try {
    planner::checked_instruction(args.positional().front());
  } catch (const planner::InstructionError& e) {
    throw UsageError(e.what());
  }
  const auto plan_options = planner_options(args);
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  const auto registry = load_skills(args, scene, "run");
  const auto affordance = load_affordance(args, robot, scene, registry);
  const auto models = load_language_models(args);
  planner::Planner planner(models, affordance, registry, plan_options);

  sim::Kitchen kitchen(robot, scene, static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 62)));
  if (args.value("seed")) kitchen.randomize();
  kitchen.noise.enabled = args.flag("noise");
  const auto start = planner::layout_of(kitchen);
  const auto initial = kitchen.symbolic();
  const bool json = args.flag("json");
  const std::size_t top = args.flag("all") ? 0 : kTableRows;
  if (!json) {
    const auto files = language_model_files(args);
    for (std::size_t m = 0; m < files.size(); ++m) {
      const planner::PromptFormat& format = planner.prompt_formats()[m];
      if (format.style() != planner::PromptStyle::native)
        std::cout << "prompt of " << files[m] << ": " << format.describe() << "\n";
    }
  }
  const auto planning_began = std::chrono::steady_clock::now();
  const auto result = planner.run(args.positional().front(), kitchen, [&](const planner::StepRecord& step) {
    if (!json) std::cout << planner::step_text(step, plan_options.mode, top) << "\n" << std::flush;
  });
  const auto ended = std::chrono::steady_clock::now();
  const double planning_s = std::chrono::duration<double>(ended - planning_began).count();
  const double total_s = std::chrono::duration<double>(ended - began).count();
  std::vector<double> decisions;
  for (const auto& s : result.steps) decisions.push_back(s.decision_ms);

  if (const auto html = args.value("html")) {
    std::ofstream out(*html, std::ios::binary);
    out << planner::run_html(result, kitchen.scene(), start);
    if (!out.flush()) throw std::runtime_error("cannot write " + *html);
  }
  if (json) {
    auto j = planner::to_json(result);
    j["decision_ms_median"] = bench::median(decisions);
    j["planning_s"] = planning_s;
    j["wall_s"] = total_s;
    std::cout << j.dump(2) << "\n";
  } else {
    char timing[160];
    std::snprintf(timing, sizeof timing,
                  "%zu steps, %.2f s planning and execution (%.2f s with loading), decision median %.1f ms",
                  result.steps.size(), planning_s, total_s, bench::median(decisions));
    if (!result.corrections.empty()) std::cout << planner::read_as_text(result.instruction, result.corrections) << "\n";
    std::cout << result.message << "\n"
              << timing << "\n"
              << "final state: " << state_summary(result.final_state) << "; "
              << moved_objects(initial, result.final_state) << "\n";
  }
  if (result.end != planner::RunEnd::done) {
    std::cout.flush();
    std::cerr << "saycan run: " << result.message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command run_command() {
  return {"run", "plan and carry out an instruction in the simulated kitchen, showing every step's scores",
          "usage: saycan run \"TEXT\" [--mode M] [--all] [--json] [--html FILE] [--model GGUF] [--affordance MODEL]\n"
          "\n"
          "Runs the SayCan loop in-process: at each step every skill gets the language model's\n"
          "probability p_LM (how relevant its text is to the instruction and the steps so far) and the\n"
          "affordance V (how likely it succeeds from the current state); the skill with the highest\n"
          "p_LM × V runs in the simulated kitchen, and its outcome goes into the next step's prompt.\n"
          "Prints each step's best rows, the chosen one marked, then how the run ended. Exits 1 when\n"
          "it did not end by choosing \"done\".\n",
          join({{
                    {"all", "", "print every skill's row, not the best five"},
                    {"json", "",
                     "the whole run as one JSON object: {\"instruction\", \"mode\", \"steps\": [{\"skill\", \"ok\", "
                     "\"reason\", \"decision_ms\", \"scores\": [...]}], \"done\", \"final_state\", ...}"},
                    {"html", "FILE",
                     "also write the run as a self-contained page: the tables, a heat map of the combined scores, the "
                     "kitchen from above with the robot's path"},
                    {"seed", "S", "start from a seeded random kitchen (as `saycan world --seed S` shows)"},
                    {"noise", "", "the noise model on: grasps may slip, the base stops a little off"},
                },
                kPlannerOptions,
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
