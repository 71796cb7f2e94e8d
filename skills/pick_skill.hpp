// "pick up the coke can": the gripper comes down on the object from above (IK to a grasp
// from the object's pose, a planned motion to above it, a straight descent), closes, lifts it
// straight up and carries it back in the tucked pose. Where the arm cannot make the grasp from
// where the robot stands at the object's location, the robot moves along the surface to face
// the object and tries again: an arm of less reach than the shipped one then still picks.
#pragma once

#include "skills/kitchen_layout.hpp"
#include "skills/skill.hpp"

namespace saycan::skills {

inline constexpr double kApproachDistance = 0.10;  // m above a grasp or a placement

class PickSkill : public Skill {
 public:
  PickSkill(const sim::SceneObject& object, KitchenLayout layout);
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::string object_;
  KitchenLayout layout_;
};

// How far `point` lies from the arm's base in the floor plane at the robot's current state.
double horizontal_reach(sim::Kitchen& kitchen, const Eigen::Vector3d& point);
// "with the user", "in the trash can", "on the floor": where a place is, in words.
std::string place_phrase(const std::string& place);

}  // namespace saycan::skills
