// A plugin built against other headers: its entry point must never run.
#include "skills/skill_plugin.h"
#include "test_skill.hpp"

extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI + 41;

extern "C" int saycan_register_skills(saycan::skills::PluginContext* context) {
  context->add(std::make_shared<TestSkill>("skill from the wrong abi"));
  return 0;
}
