// Which skill a rollout attempts from a state: mostly one the ideal effects allow, its
// family drawn first so that rare families (put down needs something held) are tried as
// often as common ones; otherwise any skill, so that failures are seen too.
#pragma once

#include "skills/skill_registry.hpp"

#include <functional>
#include <random>

namespace saycan::skills {

// `allowed` narrows the skills drawn from (data collection holds some objects out).
const Skill& sample_skill(const SkillRegistry& registry, const sim::SymbolicState& state, std::mt19937_64& rng,
                          double feasible_share = 0.8, const std::function<bool(const Skill&)>& allowed = {});

}  // namespace saycan::skills
