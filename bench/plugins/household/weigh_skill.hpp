// "weigh the orange": with the orange in the gripper, the arm in its carry pose lifts it
// straight up and holds it still, where a wrist force sensor would read its weight, then
// lowers it back to the carry pose. The simulation has no force sensor and no time without
// motion, so what it does is the lift and the return, planned and checked for collisions.
#pragma once

#include "skills/skill.hpp"

namespace saycan::household {

class WeighSkill : public skills::Skill {
 public:
  explicit WeighSkill(const sim::SceneObject& object);
  skills::SkillOutcome execute(sim::Kitchen& kitchen) const override;
  // Possible wherever the robot is, with the object in hand; it moves nothing.
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::string object_;
};

}  // namespace saycan::household
