// A plugin that registers one skill and then throws: the skill must not stay.
#include "skills/skill_plugin.h"
#include "test_skill.hpp"

#include <stdexcept>

extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI;

extern "C" int saycan_register_skills(saycan::skills::PluginContext* context) {
  context->add(std::make_shared<TestSkill>("skill before the throw"));
  throw std::runtime_error("the plugin's calibration file is missing");
}
