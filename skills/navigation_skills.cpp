#include "skills/navigation_skills.hpp"

#include "skills/execution.hpp"
#include "skills/skill_family.hpp"

namespace saycan::skills {

FindSkill::FindSkill(const sim::SceneObject& object, KitchenLayout layout)
    : Skill("find " + with_article(object.name), {family::kFind, attributes_of(object), std::nullopt}),
      object_(object.name),
      layout_(std::move(layout)) {}

SkillOutcome FindSkill::execute(sim::Kitchen& kitchen) const {
  Execution run(kitchen);
  const std::string place = kitchen.place_of(object_);
  if (place == "gripper") return run.outcome();  // in hand: found where the robot is
  const auto location = layout_.location_of(place);
  if (!location) return run.refuse("the " + object_ + " is nowhere the robot can look (" + place + ")");
  const auto& loc = kitchen.scene().location(*location);
  // On a surface the robot stops in front of the object; anywhere else at the location.
  sim::BasePose goal = loc.nav;
  if (place == loc.name && loc.surface)
    goal = kitchen.scene().approach_pose(loc, kitchen.object_pose(object_).translation().head<2>());
  run.navigate(goal, "cannot drive to the " + loc.name);
  return run.outcome();
}

bool FindSkill::apply_ideal(sim::SymbolicState& state) const {
  const auto it = state.objects.find(object_);
  if (it == state.objects.end()) return false;
  if (it->second == "gripper") return true;
  const auto location = layout_.location_of(it->second);
  if (!location) return false;
  state.robot_at = *location;
  return true;
}

GoToSkill::GoToSkill(const sim::Location& location)
    : Skill("go to the " + location.name, {family::kGoTo, std::nullopt, attributes_of(location)}),
      location_(location.name) {}

SkillOutcome GoToSkill::execute(sim::Kitchen& kitchen) const {
  Execution run(kitchen);
  run.navigate(kitchen.scene().location(location_).nav, "cannot drive to the " + location_);
  return run.outcome();
}

bool GoToSkill::apply_ideal(sim::SymbolicState& state) const {
  state.robot_at = location_;
  return true;
}

DoneSkill::DoneSkill() : Skill("done", {family::kDone, std::nullopt, std::nullopt}) {}

SkillOutcome DoneSkill::execute(sim::Kitchen& kitchen) const { return Execution(kitchen).outcome(); }

bool DoneSkill::apply_ideal(sim::SymbolicState&) const { return true; }

}  // namespace saycan::skills
