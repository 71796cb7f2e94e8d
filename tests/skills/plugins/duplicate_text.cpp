// A plugin that registers a new skill, then one whose text is built in, and swallows the
// refusal: it must still be rejected whole.
#include "skills/skill_plugin.h"
#include "test_skill.hpp"

#include <stdexcept>

extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI;

extern "C" int saycan_register_skills(saycan::skills::PluginContext* context) {
  context->add(std::make_shared<TestSkill>("skill before the duplicate"));
  try {
    context->add(std::make_shared<TestSkill>("go to the table"));
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
