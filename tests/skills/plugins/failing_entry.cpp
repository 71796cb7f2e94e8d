// A plugin whose entry point reports failure after registering a skill: the skill must not stay.
#include "skills/skill_plugin.h"
#include "test_skill.hpp"

extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI;

extern "C" int saycan_register_skills(saycan::skills::PluginContext* context) {
  context->add(std::make_shared<TestSkill>("skill before the failure"));
  return 3;
}
