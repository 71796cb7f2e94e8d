#include "planner/planner.hpp"

#include "planner/failure_memory.hpp"
#include "skills/skill_family.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace saycan::planner {
namespace {

// The texts whose words are the kitchen's: the skills' and the worked dialogues'.
std::vector<std::string> kitchen_texts(std::vector<std::string> skills) {
  skills.push_back(few_shot_header());
  return skills;
}

// The skills chosen `max_repeats` times in a row up to now may not be chosen again.
std::vector<bool> excluded_after(const std::vector<StepRecord>& steps, const std::vector<std::string>& skills,
                                 int max_repeats) {
  std::vector<bool> out(skills.size(), false);
  if (max_repeats < 1 || steps.size() < static_cast<std::size_t>(max_repeats)) return out;
  const std::string& last = steps.back().chosen;
  for (std::size_t k = steps.size() - static_cast<std::size_t>(max_repeats); k < steps.size(); ++k) {
    if (steps[k].chosen != last) return out;
  }
  for (std::size_t i = 0; i < skills.size(); ++i) out[i] = skills[i] == last;
  return out;
}

std::string best_candidates(const std::vector<ScoreRow>& rows, std::size_t count) {
  std::string out;
  const auto ranked = by_rank(rows);
  for (std::size_t k = 0; k < std::min(count, ranked.size()); ++k) {
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, " (p_LM %.3g, V %.3g, combined %.3g)", ranked[k]->lm, ranked[k]->affordance,
                  ranked[k]->combined);
    out += (k == 0 ? "" : ", ") + ranked[k]->skill + numbers;
  }
  return out;
}

// ", right after a failed step (pick up the apple: it slipped)", or nothing; `run.end` set.
std::string after_failure(const RunResult& run) {
  const StepRecord* failed = failed_step_before_end(run);
  return failed == nullptr ? "" : ", right after a failed step (" + failed->chosen + ": " + failed->reason + ")";
}

}  // namespace

Planner::Planner(std::span<const lm::LanguageModel> lms, const affordance::AffordanceScorer& affordance,
                 const skills::SkillRegistry& registry, PlannerOptions options)
    : registry_(registry),
      options_(options),
      skills_(registry.texts()),
      relevance_(lms, skills_, options.likelihood, options.prompt),
      spelling_(lms.front().tokenizer().vocabulary(), kitchen_texts(skills_)),
      affordance_(affordance) {
  if (options_.step_limit < 1)
    throw std::invalid_argument("the step limit must be at least 1, not " + std::to_string(options_.step_limit));
}

RunResult Planner::run(std::string_view instruction, sim::Kitchen& kitchen,
                       const std::function<void(const StepRecord&)>& on_step, const std::atomic<bool>* cancel) {
  RunResult result;
  result.instruction = checked_instruction(instruction);
  relevance_.check_request(result.instruction);
  if (options_.spelling) result.instruction = spelling_.correct(result.instruction, &result.corrections);
  result.mode = options_.mode;
  result.start = kitchen.sim().state().base;
  result.end = RunEnd::step_limit;
  Dialogue dialogue{options_.scene_line ? scene_line(kitchen.symbolic()) : "", result.instruction, {}};
  FailureMemory failed;
  for (int k = 1;; ++k) {
    if (cancel != nullptr && cancel->load()) {
      result.end = RunEnd::canceled;
      result.message = "canceled after " + std::to_string(k - 1) + " steps";
      break;
    }
    if (k > options_.step_limit) {
      const int failures = failed_step_count(result);
      result.message = "no 'done' within the step limit of " + std::to_string(options_.step_limit) + "; " +
                       (failures == 0 ? "none" : std::to_string(failures)) + " of its steps failed" +
                       after_failure(result);
      break;
    }
    const auto began = std::chrono::steady_clock::now();
    const auto lm = relevance_.score(dialogue);
    if (!lm) {
      const std::string context =
          "the language model's context of " + std::to_string(relevance_.context_tokens()) + " tokens";
      if (k == 1) throw InstructionError("the instruction does not fit " + context);
      result.message =
          "after " + std::to_string(k - 1) + " steps the dialogue no longer fits " + context + after_failure(result);
      break;
    }
    const sim::SymbolicState state = kitchen.symbolic();
    const Eigen::VectorXf& values = affordance_.score(kitchen);
    const std::vector<double> affordance(values.data(), values.data() + values.size());
    std::vector<int> failures;
    std::vector<bool> refused;
    failures.reserve(skills_.size());
    refused.reserve(skills_.size());
    for (const auto& skill : skills_) {
      failures.push_back(failed.failures(state, skill));
      refused.push_back(failed.refused(state, skill));
    }
    StepRecord step;
    step.index = k;
    step.rows = score_table(skills_, *lm, affordance, options_.mode,
                            excluded_after(result.steps, skills_, options_.max_repeats), failures, refused);
    const ScoreRow& best = *by_rank(step.rows).front();
    step.decision_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
    if (!(best.combined > options_.floor)) {
      result.end = RunEnd::infeasible;
      char floor[32];
      std::snprintf(floor, sizeof floor, "%g", options_.floor);
      result.message = "cannot do this here: no skill scores above " + std::string(floor) + " at step " +
                       std::to_string(k) + after_failure(result) + "; the best were " + best_candidates(step.rows, 3);
      break;
    }
    const skills::Skill& skill = registry_.at(best.skill);
    const skills::SkillOutcome outcome = skill.execute(kitchen);
    if (outcome.ok) {
      failed.forget();
    } else if (kitchen.symbolic() == state) {
      failed.record(state, best.skill, outcome.refused);
    }
    step.chosen = best.skill;
    step.ok = outcome.ok;
    step.reason = outcome.reason;
    step.duration_s = outcome.duration;
    step.base = kitchen.sim().state().base;
    dialogue.steps.push_back({step.chosen, !step.ok});
    result.steps.push_back(std::move(step));
    if (on_step) on_step(result.steps.back());
    if (skill.family() == skills::family::kDone) {
      result.end = RunEnd::done;
      result.message = "done after " + std::to_string(k) + " steps" + after_failure(result);
      break;
    }
  }
  result.final_state = kitchen.symbolic();
  return result;
}

}  // namespace saycan::planner
