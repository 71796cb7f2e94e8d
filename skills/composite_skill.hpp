// A skill made of other skills run in order, as a manifest declares it ("throw away the coke
// can": find it, pick it up, go to the trash can, put it down). It acts only through its
// steps' own executors, so it is exactly as physical as they are.
#pragma once

#include "skills/skill.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace saycan::skills {

// A manifest's skill may nest composites this deep and expand to this many steps that are not
// composites. Each step runs, so a skill past them would never end: a DAG of 60 levels whose
// skills each name the one below twice expands to 2^60 steps.
inline constexpr std::size_t kMaxCompositeDepth = 32;
inline constexpr std::size_t kMaxCompositeSteps = 1000;

class CompositeSkill : public Skill {
 public:
  // The goal has family "composite", the first object and the last location of the steps: what
  // is acted on, and where it ends up. The steps are shared, so that a step from a plugin keeps
  // its library loaded as long as this skill exists.
  CompositeSkill(std::string text, std::vector<std::shared_ptr<const Skill>> steps);

  const std::vector<std::shared_ptr<const Skill>>& steps() const { return steps_; }
  // 1 for a composite of other skills only, one more for each level of composites inside.
  std::size_t depth() const { return depth_; }
  // The steps that are not composites it runs when every step succeeds, counting a shared
  // step each time; at most kMaxCompositeSteps + 1, so that the count itself cannot overflow.
  std::size_t expanded_steps() const { return expanded_steps_; }

  // Stops at the first step that fails, with a reason that names it.
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  // Possible only when every step is possible after the ones before it.
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::vector<std::shared_ptr<const Skill>> steps_;
  std::size_t depth_ = 1;
  std::size_t expanded_steps_ = 0;
};

}  // namespace saycan::skills
