// A skill that does nothing, for the test plugins: what they get wrong is how they register.
#pragma once

#include "skills/skill.hpp"

class TestSkill : public saycan::skills::Skill {
 public:
  explicit TestSkill(std::string text) : Skill(std::move(text), {"test", std::nullopt, std::nullopt}) {}
  saycan::skills::SkillOutcome execute(saycan::sim::Kitchen&) const override { return {true, "", 0.0}; }
  bool apply_ideal(saycan::sim::SymbolicState&) const override { return true; }
};
