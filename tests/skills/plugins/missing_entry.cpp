// A plugin with the right ABI version and no saycan_register_skills.
#include "skills/skill_plugin.h"

extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI;
