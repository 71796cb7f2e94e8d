// "sweep the floor": wherever the robot stands, with the gripper empty, the arm brings the
// gripper as low over the free floor beside or ahead of the robot as it can reach (a few cm
// above the floor, or the lowest height where a collision-free arm pose exists) and sweeps it
// in straight strokes across, there and back, then tucks. Nothing in the kitchen moves.
#pragma once

#include "skills/skill.hpp"

namespace saycan::household {

class SweepSkill : public skills::Skill {
 public:
  SweepSkill();
  skills::SkillOutcome execute(sim::Kitchen& kitchen) const override;
  // Possible at any location with the gripper empty; it changes no part of the symbolic state.
  bool apply_ideal(sim::SymbolicState& state) const override;
};

}  // namespace saycan::household
