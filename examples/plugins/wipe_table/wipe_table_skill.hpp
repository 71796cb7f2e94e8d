// "wipe the table": with the sponge in the gripper and the robot at the table, the sponge
// sweeps the part of the table top the arm reaches, in parallel straight strokes just above
// the surface that go around whatever stands on it, and the arm tucks again.
#pragma once

#include "skills/skill.hpp"

namespace saycan::examples {

class WipeTableSkill : public skills::Skill {
 public:
  WipeTableSkill(const sim::Location& table, const sim::SceneObject& sponge);
  skills::SkillOutcome execute(sim::Kitchen& kitchen) const override;
  // Wiping moves nothing: it is possible with the sponge in hand at the table, and changes no
  // part of the symbolic state.
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::string table_;
  std::string sponge_;
};

}  // namespace saycan::examples
