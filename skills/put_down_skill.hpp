// "put down the coke can": on a free spot of the surface where the robot is (found by
// sampling), into the open drawer at the drawer's location, into the user's hand or into the
// trash can, wherever the robot stands; then the arm tucks.
#pragma once

#include "skills/kitchen_layout.hpp"
#include "skills/skill.hpp"

namespace saycan::skills {

class Execution;

class PutDownSkill : public Skill {
 public:
  PutDownSkill(const sim::SceneObject& object, KitchenLayout layout);
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  SkillOutcome place_on(sim::Kitchen& kitchen, Execution& run, const sim::Surface& surface, const std::string& where) const;

  std::string object_;
  KitchenLayout layout_;
};

}  // namespace saycan::skills
