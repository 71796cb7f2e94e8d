// saycan eval-lm: the language model alone, teacher-forced: given the instruction and the
// correct steps so far, is a correct next skill the one it ranks first among all skills?
#include "bench/statistics.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "cli/planner_loading.hpp"
#include "cli/world_loading.hpp"
#include "planner/benchmark_file.hpp"
#include "planner/json_lines_file.hpp"
#include "planner/oracle.hpp"
#include "planner/relevance.hpp"
#include "sim/json_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>

namespace saycan::cli {
namespace {

// One dialogue to force through: each step's correct answers, and the step the dialogue took.
struct ForcedDialogue {
  std::string family;
  planner::Dialogue dialogue;  // every step, in order
  std::vector<std::set<std::string>> accept;
  std::vector<std::string> taken;  // ends in "done"
};

struct SetResult {
  int steps = 0, top1 = 0;
  std::map<std::string, std::pair<int, int>> by_family;  // steps, top1
  nlohmann::json misses = nlohmann::json::array();
  int unsolved = 0;  // benchmark instructions the oracle found no plan for
  double top1_share() const { return steps == 0 ? 0.0 : static_cast<double>(top1) / steps; }
};

class Forcer {
 public:
  Forcer(std::span<const lm::LanguageModel> models, const skills::SkillRegistry& registry,
         planner::SkillLikelihood likelihood)
      : skills_(registry.texts()), relevance_(models, skills_, likelihood) {}

  void force(const ForcedDialogue& d, SetResult& out) {
    planner::Dialogue so_far{d.dialogue.scene, d.dialogue.instruction, {}};
    for (std::size_t i = 0; i < d.taken.size(); ++i) {
      const auto began = std::chrono::steady_clock::now();
      const auto p = relevance_.score(so_far);
      step_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count());
      // The first of equal probabilities, in registry order, as the planner breaks ties; a
      // dialogue too long for the context is a miss.
      const std::string chosen =
          p ? skills_[static_cast<std::size_t>(std::max_element(p->begin(), p->end()) - p->begin())]
            : "(no room in the context)";
      const bool right = d.accept[i].count(chosen) != 0;
      ++out.steps;
      out.top1 += right;
      auto& [family_steps, family_top1] = out.by_family[d.family];
      ++family_steps;
      family_top1 += right;
      if (!right) {
        out.misses.push_back({{"instruction", d.dialogue.instruction},
                              {"scene", d.dialogue.scene},
                              {"step", i + 1},
                              {"chose", chosen},
                              {"expected", std::vector<std::string>(d.accept[i].begin(), d.accept[i].end())}});
      }
      if (i < d.dialogue.steps.size()) so_far.steps.push_back(d.dialogue.steps[i]);
    }
  }

  const std::vector<double>& step_ms() const { return step_ms_; }

 private:
  std::vector<std::string> skills_;
  planner::RelevanceScorer relevance_;
  std::vector<double> step_ms_;
};

// Held-out generated dialogues: {"family", "instruction", "plan": [..., "done"], "failed": [step
// indices], "accept": [[skills as right as the plan's at each step]], "initial"?: {"robot_at",
// "holding", "drawer", "objects"}} (with "initial" the dialogue has a Scene line).
std::vector<ForcedDialogue> read_heldout(const std::filesystem::path& file, const sim::Scene& scene) {
  const planner::SceneNames names(scene);
  std::vector<ForcedDialogue> out;
  planner::for_each_json_line(
      file, "a file of held-out dialogues", [&](const nlohmann::json& j, int, const std::string& where) {
        const sim::JsonReader r(j, where);
        ForcedDialogue d;
        d.family = r.at("family").string();
        d.dialogue.instruction = r.at("instruction").string();
        std::set<std::size_t> failed;
        if (r.has("failed")) {
          for (std::size_t k = 0; k < r.at("failed").size(); ++k)
            failed.insert(static_cast<std::size_t>(r.at("failed").at(k).number()));
        }
        const auto plan = r.at("plan");
        const auto accept = r.at("accept");
        if (accept.size() != plan.size())
          accept.fail("has " + std::to_string(accept.size()) + " steps, the plan " + std::to_string(plan.size()));
        for (std::size_t k = 0; k < plan.size(); ++k) {
          d.taken.push_back(plan.at(k).string());
          std::set<std::string> right;
          for (std::size_t a = 0; a < accept.at(k).size(); ++a) right.insert(accept.at(k).at(a).string());
          d.accept.push_back(std::move(right));
          if (k + 1 < plan.size()) d.dialogue.steps.push_back({d.taken.back(), failed.count(k) != 0});
        }
        if (d.taken.empty() || d.taken.back() != "done") plan.fail("must end in \"done\"");
        if (r.has("initial")) {
          d.dialogue.scene = planner::scene_line(
              planner::initial_state(planner::read_initial(r.at("initial"), names), planner::scene_state(scene)));
        }
        out.push_back(std::move(d));
      });
  return out;
}

// Benchmark instructions: the oracle's plan from the initial state, and at each of its steps
// every correct next skill.
std::vector<ForcedDialogue> oracle_dialogues(const std::vector<planner::BenchmarkInstruction>& instructions,
                                             const sim::Scene& scene, const skills::SkillRegistry& registry,
                                             SetResult& result) {
  const planner::Oracle oracle(registry);
  std::vector<ForcedDialogue> out;
  for (const auto& b : instructions) {
    sim::SymbolicState state = planner::initial_state(b, planner::scene_state(scene));
    const auto answer = oracle.solve(state, b.success);
    if (!answer) {
      ++result.unsolved;
      continue;
    }
    ForcedDialogue d;
    d.family = b.family;
    d.dialogue = {planner::scene_line(state), b.instruction, {}};
    for (const auto& skill : answer->plan) {
      const auto here = oracle.solve(state, b.success);
      d.accept.emplace_back(here ? std::set<std::string>(here->next.begin(), here->next.end())
                                 : std::set<std::string>{skill});
      d.taken.push_back(skill);
      if (skill != "done") d.dialogue.steps.push_back({skill, false});
      registry.at(skill).apply_ideal(state);
    }
    out.push_back(std::move(d));
  }
  return out;
}

nlohmann::json set_json(const SetResult& r) {
  nlohmann::json families = nlohmann::json::object();
  for (const auto& [name, counts] : r.by_family)
    families[name] = {{"steps", counts.first}, {"top1", static_cast<double>(counts.second) / counts.first}};
  nlohmann::json out = {{"top1", r.top1_share()}, {"steps", r.steps}, {"families", families}, {"misses", r.misses}};
  if (r.unsolved > 0) out["unsolved"] = r.unsolved;
  return out;
}

// --robot is taken as by every command of the world (kWorldOptions), so that a script passes
// all of them the same world; the language model needs the scene alone.
int run(const Args& args) {
  const FigureFloors floors(args);
  const auto bench_dir = sim::models_dir().parent_path() / "bench";
  const auto scene = load_scene(args);
  const auto registry = load_skills(args, scene, "eval-lm");
  const auto models = load_language_models(args);
  Forcer forcer(models, registry, skill_likelihood(args));

  struct Set {
    std::string key;  // top1_<key>
    std::filesystem::path file;
    bool generated;  // held-out generated dialogues, not benchmark instructions
  };
  const std::vector<Set> sets = {
      {"heldout", args.value_or("heldout", (bench_dir / "lm_heldout.jsonl").string()), true},
      {"bench", args.value_or("bench", (bench_dir / "instructions.jsonl").string()), false},
      {"paraphrase", args.value_or("paraphrases", (bench_dir / "paraphrases.jsonl").string()), false},
  };
  nlohmann::json out = nlohmann::json::object();
  for (const auto& set : sets) {
    if (!std::filesystem::exists(set.file)) {
      std::cerr << "saycan eval-lm: " << set.file.string() << " is not there; no top1_" << set.key << "\n";
      out["top1_" + set.key] = nullptr;
      continue;
    }
    SetResult result;
    const auto dialogues = set.generated
                               ? read_heldout(set.file, scene)
                               : oracle_dialogues(planner::read_benchmark(set.file, scene), scene, registry, result);
    for (std::size_t k = 0; k < dialogues.size(); ++k) {
      if (!args.flag("quiet")) std::cerr << "\r\033[K" << set.key << " " << k << "/" << dialogues.size() << std::flush;
      forcer.force(dialogues[k], result);
    }
    if (!args.flag("quiet")) std::cerr << "\r\033[K";
    out["top1_" + set.key] = result.top1_share();
    out[set.key] = set_json(result);
    out[set.key]["file"] = set.file.string();
  }
  out["score_step_ms"] = bench::median(forcer.step_ms());
  out["skills"] = registry.size();
  out["models"] = language_model_files(args);
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
    floors.check(out);
    return 0;
  }
  for (const auto& set : sets) {
    char line[200];
    if (out["top1_" + set.key].is_null()) {
      std::snprintf(line, sizeof line, "top1_%-11s -   (no %s)\n", set.key.c_str(), set.file.string().c_str());
    } else {
      std::snprintf(line, sizeof line, "top1_%-11s %.3f  (%d steps", set.key.c_str(),
                    out["top1_" + set.key].get<double>(), out[set.key]["steps"].get<int>());
      std::cout << line;
      std::string families;
      for (const auto& [name, f] : out[set.key]["families"].items()) {
        std::snprintf(line, sizeof line, "%s %s %.2f", families.empty() ? ";" : ",", name.c_str(),
                      f["top1"].get<double>());
        families += line;
      }
      std::snprintf(line, sizeof line, "%s)\n", families.c_str());
    }
    std::cout << line;
  }
  char timing[120];
  std::snprintf(timing, sizeof timing, "score_step_ms     %.1f  (all %zu skills, one step, median)\n",
                out["score_step_ms"].get<double>(), registry.size());
  std::cout << timing;
  floors.check(out);
  return 0;
}

}  // namespace

Command eval_lm_command() {
  return {
      "eval-lm", "the language model alone: is the correct next skill ranked first?",
      "usage: saycan eval-lm [--model GGUF] [--json] [--min KEY=VALUE]\n"
      "\n"
      "Teacher-forced: for each step of a correct plan, the prompt holds the instruction and the\n"
      "correct steps before it, and the step counts as right when the skill the model ranks first\n"
      "among all skills is a correct one there. Three sets: held-out generated dialogues (their\n"
      "\"accept\" lists say what is correct), the benchmark's instructions and the hand-written\n"
      "paraphrases (the symbolic oracle's plans, and at each step every skill that starts a\n"
      "shortest plan from there). Also the median time to score every skill for one step.\n",
      join({{
                {"heldout", "FILE", "held-out dialogues (default bench/lm_heldout.jsonl)"},
                {"bench", "FILE", "benchmark instructions (default bench/instructions.jsonl)"},
                {"paraphrases", "FILE", "paraphrased instructions (default bench/paraphrases.jsonl)"},
                kPluginsOption,
                {"json", "",
                 "{\"top1_heldout\", \"top1_bench\", \"top1_paraphrase\", \"score_step_ms\", and per set {\"top1\", "
                 "\"steps\", \"families\", \"misses\": [...]}}"},
                kQuietOption,
                min_option("top1_heldout"),
            },
            {kModelOption},
            kLikelihoodOptions,
            kWorldOptions}),
      run};
}

}  // namespace saycan::cli
