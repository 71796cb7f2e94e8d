#include "planner/benchmark_file.hpp"

#include "planner/benchmark_error.hpp"
#include "planner/json_lines_file.hpp"
#include "planner/scene_names.hpp"
#include "sim/error.hpp"

#include <nlohmann/json.hpp>

namespace saycan::planner {
namespace {

std::string non_empty(const sim::JsonReader& j) {
  std::string s = j.string();
  if (s.find_first_not_of(" \t") == std::string::npos) j.fail("expected a non-empty string");
  return s;
}

BenchmarkInstruction read_instruction(const sim::JsonReader& j, const sim::Scene& scene, const SceneNames& names) {
  j.require_object({"id", "family", "class", "instruction", "initial", "success"});
  std::string id = non_empty(j.at("id"));
  std::string family = non_empty(j.at("family"));
  std::string instruction_class = j.has("class") ? non_empty(j.at("class")) : std::string();
  std::string instruction = non_empty(j.at("instruction"));
  InitialState initial = j.has("initial") ? read_initial(j.at("initial"), names) : InitialState{};
  return {std::move(id),
          std::move(family),
          std::move(instruction_class),
          std::move(instruction),
          std::move(initial),
          SuccessPredicate::parse(j.at("success"), scene),
          j.path()};
}

std::string where_not(const sim::SymbolicState& got, const sim::SymbolicState& wanted) {
  auto name = [](const std::optional<std::string>& s) { return s ? *s : std::string("nothing"); };
  if (got.robot_at != wanted.robot_at)
    return "the robot is at " + name(got.robot_at) + ", not the " + name(wanted.robot_at);
  if (got.holding != wanted.holding) return "the gripper holds " + name(got.holding) + ", not " + name(wanted.holding);
  for (const auto& [object, place] : wanted.objects) {
    const auto it = got.objects.find(object);
    if (it == got.objects.end() || it->second != place) return "the " + object + " is not at the " + place;
  }
  for (const auto& [drawer, open] : wanted.drawers_open) {
    if (got.drawers_open.count(drawer) == 0 || got.drawers_open.at(drawer) != open)
      return "the " + drawer + " is not " + (open ? "open" : "closed");
  }
  return "it differs from what was asked";
}

}  // namespace

InitialState read_initial(const sim::JsonReader& j, const SceneNames& names) {
  j.require_object({"robot_at", "holding", "objects", "drawer"});
  InitialState initial;
  if (j.has("robot_at")) initial.robot_at = names.location(j.at("robot_at"));
  if (j.has("holding") && !j.at("holding").value().is_null()) initial.holding = names.object(j.at("holding"));
  if (j.has("objects")) {
    const sim::JsonReader objects = j.at("objects");
    if (!objects.value().is_object()) objects.fail("expected an object {\"object\": \"place\", ...}");
    for (const auto& item : objects.value().items()) {
      const sim::JsonReader entry = objects.at(item.key());
      const std::string object = names.object(sim::JsonReader(nlohmann::json(item.key()), entry.path()));
      const std::string place = names.place(entry);
      if (place == "gripper") entry.fail("an object is put in the gripper with \"holding\"");
      if (initial.holding == object) entry.fail("the " + object + " is held (initial.holding)");
      initial.objects[object] = place;
    }
  }
  if (j.has("drawer")) {
    names.drawer(j.at("drawer"));
    initial.drawer_open = SceneNames::drawer_open(j.at("drawer"));
  }
  return initial;
}

std::vector<BenchmarkInstruction> read_benchmark(const std::filesystem::path& file, const sim::Scene& scene) {
  const SceneNames names(scene);
  std::vector<BenchmarkInstruction> instructions;
  std::map<std::string, int> first_line;  // id -> line
  for_each_json_line(file, "a benchmark file", [&](const nlohmann::json& json, int line, const std::string& where) {
    try {
      BenchmarkInstruction b = read_instruction(sim::JsonReader(json, where), scene, names);
      if (const auto [it, fresh] = first_line.emplace(b.id, line); !fresh) {
        throw BenchmarkError(where + ": id: '" + b.id + "' is already the id of line " + std::to_string(it->second));
      }
      instructions.push_back(std::move(b));
    } catch (const sim::SimError& e) {
      throw BenchmarkError(e.what());
    }
  });
  if (instructions.empty()) throw BenchmarkError(file.string() + ": holds no instruction");
  return instructions;
}

void check_skills(const std::vector<BenchmarkInstruction>& instructions, const skills::SkillRegistry& registry) {
  for (const auto& i : instructions) {
    for (const auto& text : i.success.skills()) {
      if (registry.entry(text) == nullptr) {
        throw BenchmarkError(i.where + ": success: did: no skill '" + text +
                             "' (a plugged-in skill needs its plugin: --plugins DIR)");
      }
    }
  }
}

sim::SymbolicState scene_state(const sim::Scene& scene) {
  sim::SymbolicState s;
  s.robot_at = scene.start_location();
  for (const auto& o : scene.objects()) s.objects[o.name] = o.place;
  for (const auto& d : scene.drawers()) s.drawers_open[d.name] = false;
  return s;
}

sim::SymbolicState initial_state(const InitialState& initial, sim::SymbolicState state) {
  if (initial.drawer_open) state.drawers_open.begin()->second = *initial.drawer_open;
  for (const auto& [object, place] : initial.objects) state.objects[object] = place;
  if (initial.robot_at) state.robot_at = initial.robot_at;
  if (initial.holding) {
    state.holding = initial.holding;
    state.objects[*initial.holding] = "gripper";
  }
  return state;
}

void set_up(sim::Kitchen& kitchen, const BenchmarkInstruction& instruction) {
  const InitialState& initial = instruction.initial;
  const sim::SymbolicState wanted = initial_state(instruction, kitchen.symbolic());
  const std::string where = instruction.where + ": initial: ";
  try {
    if (initial.drawer_open) {
      const auto& drawer = kitchen.scene().drawers().front();
      kitchen.set_drawer_opening(drawer.name, *initial.drawer_open ? drawer.travel : 0.0);
    }
    for (const auto& [object, place] : initial.objects) kitchen.place(object, place);
    if (initial.robot_at) kitchen.stand_at(*initial.robot_at);
    if (initial.holding && !kitchen.hold(*initial.holding)) {
      throw BenchmarkError(where + "the gripper cannot hold the " + *initial.holding + " there");
    }
  } catch (const sim::SimError& e) {
    throw BenchmarkError(where + e.what());
  }
  if (const auto contact = kitchen.world().check(kitchen.sim().state()); contact.collision) {
    throw BenchmarkError(where + "the robot is in collision (" + contact.first + " with " + contact.second + ")");
  }
  if (const auto got = kitchen.symbolic(); got != wanted) throw BenchmarkError(where + where_not(got, wanted));
}

}  // namespace saycan::planner
