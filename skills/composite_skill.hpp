// A skill made of other skills run in order, as a manifest declares it ("throw away the coke
// can": find it, pick it up, go to the trash can, put it down). It acts only through its
// steps' own executors, so it is exactly as physical as they are.
#pragma once

#include "skills/skill.hpp"

#include <memory>
#include <vector>

namespace saycan::skills {

class CompositeSkill : public Skill {
 public:
  // The goal has family "composite", the first object and the last location of the steps: what
  // is acted on, and where it ends up. The steps are shared, so that a step from a plugin keeps
  // its library loaded as long as this skill exists.
  CompositeSkill(std::string text, std::vector<std::shared_ptr<const Skill>> steps);

  const std::vector<std::shared_ptr<const Skill>>& steps() const { return steps_; }

  // Stops at the first step that fails, with a reason that names it.
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  // Possible only when every step is possible after the ones before it.
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::vector<std::shared_ptr<const Skill>> steps_;
};

}  // namespace saycan::skills
