// Running a skill in a test with the check every run deserves: execution and ideal effects
// must agree, since plan success and execution success are compared through them.
#pragma once

#include "sim/kitchen.hpp"
#include "skills/skill_registry.hpp"

#include <gtest/gtest.h>

#include <string>

namespace saycan::test {

// Runs the skill `text` and checks that, when it succeeds, the state is what its ideal effect says.
inline skills::SkillOutcome run_skill(const skills::SkillRegistry& registry, sim::Kitchen& kitchen,
                                      const std::string& text) {
  const auto& skill = registry.at(text);
  auto expected = kitchen.symbolic();
  const bool possible = skill.apply_ideal(expected);
  const auto outcome = skill.execute(kitchen);
  if (outcome.ok) {
    EXPECT_TRUE(possible) << text << " succeeded where its ideal effect says it cannot";
    EXPECT_EQ(kitchen.symbolic().to_json(), expected.to_json()) << text;
  }
  return outcome;
}

}  // namespace saycan::test
