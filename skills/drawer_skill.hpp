// "open the drawer", "close the drawer": the base stands in front of the drawer, the
// gripper takes the handle from the front, and the arm pulls or pushes it along the slide.
#pragma once

#include "skills/skill.hpp"

namespace saycan::skills {

class DrawerSkill : public Skill {
 public:
  DrawerSkill(const sim::Drawer& drawer, const sim::Location& location, bool open);
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  std::string drawer_;
  std::string location_;
  bool open_;
};

}  // namespace saycan::skills
