// "wave to the user": at the user, the arm raises the hand above the shoulder and the wrist
// waves it from side to side twice, then the arm tucks again. Nothing in the kitchen moves.
#pragma once

#include "skills/skill.hpp"

namespace saycan::household {

class WaveSkill : public skills::Skill {
 public:
  explicit WaveSkill(const sim::Location& user);
  skills::SkillOutcome execute(sim::Kitchen& kitchen) const override;
  // Possible at the user, whatever the gripper holds; it changes no part of the symbolic state.
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::string user_;
};

}  // namespace saycan::household
