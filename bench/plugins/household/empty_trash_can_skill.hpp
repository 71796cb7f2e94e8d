// "empty the trash can": at the trash can, with the gripper empty and something in the can,
// the gripper takes the can by the top of its rim nearest the robot (the can is one solid
// cylinder in the simulation, so there is no inside of the wall to grip), lifts it a little,
// tips it away from the robot about the rim, brings it back upright, sets it down where it
// stood and lets go: each a straight motion checked for collisions with the can in hand. What
// was in the can leaves the kitchen: it is then "taken out", a place outside the scene, as the
// trash can itself is outside the collision world for what is thrown in.
#pragma once

#include "skills/skill.hpp"

namespace saycan::household {

class EmptyTrashCanSkill : public skills::Skill {
 public:
  // `can`: the trash can's furniture, a single upright cylinder.
  EmptyTrashCanSkill(const sim::Location& location, const sim::Furniture& can);
  skills::SkillOutcome execute(sim::Kitchen& kitchen) const override;
  // Possible at the trash can with the gripper empty when something is in it; all of that is
  // then "taken out".
  bool apply_ideal(sim::SymbolicState& state) const override;

  static constexpr const char* kTakenOut = "taken out";

 private:
  std::string location_;
  std::string can_;
  Eigen::Vector3d centre_;  // of the cylinder, in the world
  double radius_, height_;
};

}  // namespace saycan::household
