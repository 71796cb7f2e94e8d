// Skills that move the base: "find a coke can" drives to where the object is, "go to the
// table" drives to a location; "done" ends a plan and does nothing.
#pragma once

#include "skills/kitchen_layout.hpp"
#include "skills/skill.hpp"

namespace saycan::skills {

class FindSkill : public Skill {
 public:
  FindSkill(const sim::SceneObject& object, KitchenLayout layout);
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::string object_;
  KitchenLayout layout_;
};

class GoToSkill : public Skill {
 public:
  explicit GoToSkill(const sim::Location& location);
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::string location_;
};

class DoneSkill : public Skill {
 public:
  DoneSkill();
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  bool apply_ideal(sim::SymbolicState& state) const override;
};

}  // namespace saycan::skills
