// How every household skill ends: the arm back at rest (tucked, or in its carry pose with
// something in hand), whether the skill succeeded or not, so that the next skill starts from
// a safe pose; a failure keeps its first reason.
#pragma once

#include "skills/execution.hpp"

namespace saycan::household {

skills::SkillOutcome come_to_rest(skills::Execution& run);

}  // namespace saycan::household
