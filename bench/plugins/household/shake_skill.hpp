// "shake the water bottle": with the bottle in the gripper, the arm in its carry pose, the
// wrist tips it back and forth three times, a small motion planned and checked for
// collisions with the bottle swinging along, and the arm returns to its carry pose.
#pragma once

#include "skills/skill.hpp"

namespace saycan::household {

class ShakeSkill : public skills::Skill {
 public:
  explicit ShakeSkill(const sim::SceneObject& object);
  skills::SkillOutcome execute(sim::Kitchen& kitchen) const override;
  // Possible wherever the robot is, with the object in hand; it moves nothing.
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::string object_;
};

}  // namespace saycan::household
