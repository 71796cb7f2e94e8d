// Over many random kitchens: wherever a skill's execution succeeds, the symbolic state it
// leaves is exactly what its ideal effect gives. This is what lets plan success (ideal
// effects) and execution success (the simulation) be compared at all.
#include "skills/builtin_skills.hpp"
#include "skills/skill_sampler.hpp"
#include "support/shipped_kitchen.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <random>

using namespace saycan;

namespace {

int state_count() {
  const char* env = std::getenv("SAYCAN_CONSISTENCY_STATES");
  return env != nullptr ? std::max(1, std::atoi(env)) : 1000;
}

TEST(SkillConsistency, ExecutionAgreesWithIdealEffectsOverRandomStates) {
  const auto& robot = test::shipped_robot();
  const auto& scene = test::shipped_scene();
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);

  std::mt19937_64 rng(2024);
  std::map<std::string, int> tried, succeeded;
  const int states = state_count();
  for (int i = 0; i < states; ++i) {
    sim::Kitchen kitchen(robot, scene, static_cast<std::uint64_t>(i) + 1);
    kitchen.randomize();
    const auto before = kitchen.symbolic();
    const skills::Skill& skill = skills::sample_skill(registry, before, rng);

    auto expected = before;
    const bool ideal = skill.apply_ideal(expected);
    const auto outcome = skill.execute(kitchen);
    ++tried[skill.family()];
    if (!outcome.ok) {
      if (std::getenv("SAYCAN_SHOW_FAILURES")) std::cout << skill.text() << ": " << outcome.reason << "\n";
      continue;
    }
    ++succeeded[skill.family()];
    ASSERT_TRUE(ideal) << "state " << i << ": '" << skill.text() << "' succeeded where its ideal effect is impossible\n"
                       << before.to_json().dump();
    ASSERT_EQ(kitchen.symbolic().to_json(), expected.to_json())
        << "state " << i << ": '" << skill.text() << "'\nbefore: " << before.to_json().dump();
  }
  for (const auto& [family, n] : tried) {
    std::cout << family << ": " << succeeded[family] << "/" << n << " succeeded\n";
    if (states >= 500 && family != "done") {
      EXPECT_GE(succeeded[family], 5) << family << " hardly ever succeeds";
    }
  }
}

}  // namespace
