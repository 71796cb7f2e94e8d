// Over many random kitchens: wherever a skill's execution succeeds, the symbolic state it
// leaves is exactly what its ideal effect gives. This is what lets plan success (ideal
// effects) and execution success (the simulation) be compared at all.
#include "skills/builtin_skills.hpp"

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
  const auto robot = sim::Robot::load(SAYCAN_MODELS_DIR "/robot/saycan_robot.json");
  const auto scene = sim::Scene::load(SAYCAN_MODELS_DIR "/scenes/kitchen.json");
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);

  std::mt19937_64 rng(2024);
  std::map<std::string, int> tried, succeeded;
  const int states = state_count();
  for (int i = 0; i < states; ++i) {
    sim::Kitchen kitchen(robot, scene, static_cast<std::uint64_t>(i) + 1);
    kitchen.randomize();
    const auto before = kitchen.symbolic();
    // Mostly skills the ideal model allows, a family drawn first so that rare ones (put
    // down needs something held) are compared as often as common ones; the rest anything.
    std::map<std::string, std::vector<const skills::Skill*>> possible;
    std::vector<const skills::Skill*> any;
    for (const auto& e : registry.entries()) {
      any.push_back(e.skill.get());
      auto probe = before;
      if (e.skill->apply_ideal(probe)) possible[e.skill->family()].push_back(e.skill.get());
    }
    const skills::Skill* chosen = nullptr;
    if (!possible.empty() && std::uniform_real_distribution<double>(0, 1)(rng) < 0.8) {
      auto family = possible.begin();
      std::advance(family, std::uniform_int_distribution<std::size_t>(0, possible.size() - 1)(rng));
      chosen = family->second[std::uniform_int_distribution<std::size_t>(0, family->second.size() - 1)(rng)];
    } else {
      chosen = any[std::uniform_int_distribution<std::size_t>(0, any.size() - 1)(rng)];
    }
    const skills::Skill& skill = *chosen;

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
