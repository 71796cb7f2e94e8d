// Instruction benchmark files (docs/architecture.md): one JSON object per line,
//
//   {"id": "nouns-03", "family": "nl_nouns", "instruction": "bring me a fruit",
//    "initial": {"robot_at": "table", "holding": null, "objects": {"apple": "far counter"}, "drawer": "closed"},
//    "success": {"some": {"category": "fruit", "at": "user"}}}
//
// and optionally a "class": the trait of phrasing the line tests ("misspelling", "negation", ...:
// bench/wild.jsonl), so that one instruction is counted both by what it asks and by how it is
// said. Read strictly: every key known, every name one the scene has, ids unique; blank lines are
// allowed. `initial` is optional and what it names overrides the scene's own state.
#pragma once

#include "planner/scene_names.hpp"
#include "planner/success_predicate.hpp"
#include "sim/kitchen.hpp"
#include "sim/scene.hpp"
#include "sim/symbolic_state.hpp"
#include "skills/skill_registry.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace saycan::planner {

struct InitialState {
  std::optional<std::string> robot_at;         // a location
  std::optional<std::string> holding;          // an object; none: the gripper is empty
  std::map<std::string, std::string> objects;  // object -> a location or a drawer
  std::optional<bool> drawer_open;             // the scene's one drawer
};

struct BenchmarkInstruction {
  std::string id;
  std::string family;
  std::string instruction_class;  // empty when the line has no "class"
  std::string instruction;
  InitialState initial;
  SuccessPredicate success;
  std::string where;  // "FILE:LINE", for messages about it
};

// Throws BenchmarkError "FILE:LINE: what" (the field at fault named), or "FILE: what" when the
// file cannot be read or holds no instruction.
std::vector<BenchmarkInstruction> read_benchmark(const std::filesystem::path& file, const sim::Scene& scene);

// Throws BenchmarkError "FILE:LINE: success: ..." for the first instruction whose `did` names a
// skill `registry` lacks (a plugged-in skill whose plugin was not loaded).
void check_skills(const std::vector<BenchmarkInstruction>& instructions, const skills::SkillRegistry& registry);

// The state of a kitchen just built in the scene, without building one: the robot at the start
// location, the gripper empty, every object at its place, the drawers closed.
sim::SymbolicState scene_state(const sim::Scene& scene);

// An "initial" object, its names checked against the scene's; throws BenchmarkError naming the
// field at fault.
InitialState read_initial(const sim::JsonReader& j, const SceneNames& names);

// `state` with what the initial state names overridden.
sim::SymbolicState initial_state(const InitialState& initial, sim::SymbolicState state);
inline sim::SymbolicState initial_state(const BenchmarkInstruction& instruction, sim::SymbolicState state) {
  return initial_state(instruction.initial, std::move(state));
}

// Sets a kitchen up as the instruction's initial state says: the drawer, the objects (at free
// spots within easy reach), where the robot stands, what it holds. Afterwards the kitchen's
// symbolic state is initial_state(instruction, its state before); throws BenchmarkError naming
// the instruction when that cannot be.
void set_up(sim::Kitchen& kitchen, const BenchmarkInstruction& instruction);

}  // namespace saycan::planner
