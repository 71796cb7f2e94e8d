#include "skills/composite_skill.hpp"

#include <algorithm>

namespace saycan::skills {
namespace {

GoalDescriptor goal_of(const std::vector<std::shared_ptr<const Skill>>& steps) {
  GoalDescriptor goal{"composite", std::nullopt, std::nullopt};
  for (const auto& s : steps) {
    if (!goal.object) goal.object = s->goal().object;
    if (s->goal().location) goal.location = s->goal().location;
  }
  return goal;
}

}  // namespace

CompositeSkill::CompositeSkill(std::string text, std::vector<std::shared_ptr<const Skill>> steps)
    : Skill(std::move(text), goal_of(steps)), steps_(std::move(steps)) {
  // From the steps' own counts, so that each composite is counted once however often it is
  // shared.
  for (const auto& s : steps_) {
    const auto* inner = dynamic_cast<const CompositeSkill*>(s.get());
    if (inner != nullptr) depth_ = std::max(depth_, inner->depth_ + 1);
    expanded_steps_ =
        std::min(expanded_steps_ + (inner != nullptr ? inner->expanded_steps_ : 1), kMaxCompositeSteps + 1);
  }
}

SkillOutcome CompositeSkill::execute(sim::Kitchen& kitchen) const {
  SkillOutcome total{true, "", 0.0};
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    const SkillOutcome step = steps_[i]->execute(kitchen);
    total.duration += step.duration;
    if (!step.ok) {
      total.ok = false;
      total.reason = "step " + std::to_string(i + 1) + " '" + steps_[i]->text() + "' failed: " + step.reason;
      // Only a first step's refusal is the composite's: after steps that ran, the refusal
      // depends on where they left the kitchen, which the same start need not reproduce.
      total.refused = step.refused && i == 0;
      break;
    }
  }
  return total;
}

bool CompositeSkill::apply_ideal(sim::SymbolicState& state) const {
  sim::SymbolicState after = state;
  for (const auto& s : steps_) {
    if (!s->apply_ideal(after)) return false;
  }
  state = std::move(after);
  return true;
}

}  // namespace saycan::skills
