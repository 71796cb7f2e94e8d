// A plugin whose entry point crashes the process that loads it: it must be skipped by the
// commands, which load each plugin first in a child process, and never reach them.
#include "skills/skill_plugin.h"

extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI;

extern "C" int saycan_register_skills(saycan::skills::PluginContext*) { __builtin_trap(); }
