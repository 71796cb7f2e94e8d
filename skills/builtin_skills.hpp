// The built-in skill families (docs/architecture.md) for a scene: find and pick up and put down
// per object, go to per location, open and close per drawer, and done; 53 in the kitchen.
#pragma once

#include "skills/skill_registry.hpp"

namespace saycan::skills {

void register_builtin_skills(SkillRegistry& registry, const sim::Scene& scene);

}  // namespace saycan::skills
