// The SayCan loop, closed: at each step every skill gets the LM's relevance to the
// instruction and the steps so far, and the affordance model's value at the current state;
// the skill with the best combination runs in the kitchen; its outcome (a failure written as
// such) and the state it leaves feed the next step, and a failure that left the state as it
// was lowers that skill's value there for the rest of the run (failure_memory.hpp). It ends
// when it chooses "done", at the step limit, on cancel, or when no skill scores above the
// floor; the message says when that came right after a failed step.
#pragma once

#include "affordance/affordance_scorer.hpp"
#include "lm/language_model.hpp"
#include "planner/instruction.hpp"
#include "planner/relevance.hpp"
#include "planner/run_result.hpp"
#include "planner/spelling.hpp"
#include "skills/skill_registry.hpp"

#include <atomic>
#include <functional>
#include <span>
#include <string_view>

namespace saycan::planner {

struct PlannerOptions {
  Mode mode = Mode::saycan;
  int step_limit = 16;  // a request for three objects takes 13 steps
  int max_repeats = 2;  // a skill chosen this many times in a row is excluded from the next step
  double floor = 1e-4;  // the best combined score must be above it, or the run is infeasible
  SkillLikelihood likelihood = SkillLikelihood::among_skills;
  bool scene_line = true;                       // the prompt states where the robot is, what it holds, the drawer
  PromptStyle prompt = PromptStyle::automatic;  // how each model reads the dialogue (prompt_format.hpp)
  bool spelling = true;  // the request is read in lower case, typing errors mended (spelling.hpp)
};

class Planner {
 public:
  // The registry must be the one `affordance` was built over (same skills, same order). With
  // more than one language model, p_LM is the mean of their distributions (see relevance.hpp).
  Planner(std::span<const lm::LanguageModel> lms, const affordance::AffordanceScorer& affordance,
          const skills::SkillRegistry& registry, PlannerOptions options = {});

  // Validates the instruction (see instruction.hpp) and throws InstructionError before any
  // step otherwise, also when it is too long for the language model's context. Calls on_step after every step; checks
  // `cancel` before each.
  RunResult run(std::string_view instruction, sim::Kitchen& kitchen,
                const std::function<void(const StepRecord&)>& on_step = {}, const std::atomic<bool>* cancel = nullptr);

  const PlannerOptions& options() const { return options_; }
  // How each language model reads the dialogue, in the order of the models.
  const std::vector<PromptFormat>& prompt_formats() const { return relevance_.formats(); }

 private:
  const skills::SkillRegistry& registry_;
  PlannerOptions options_;
  std::vector<std::string> skills_;  // the registry's texts, in its order
  RelevanceScorer relevance_;
  SpellingCorrector spelling_;
  affordance::AffordanceScorer affordance_;  // a copy: scoring reuses its buffers
};

}  // namespace saycan::planner
