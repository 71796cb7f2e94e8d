// The contract between saycan and a skill plugin, a shared library in a plugin directory
// (`saycan ... --plugins DIR`). A plugin exports, with C linkage so that dlsym finds them by
// these names:
//
//   extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI;
//   extern "C" int saycan_register_skills(saycan::skills::PluginContext* context);
//
// SAYCAN_SKILL_PLUGIN writes both; the plugin gives only the body that registers its skills:
//
//   SAYCAN_SKILL_PLUGIN(context) {
//     context.add(std::make_shared<MySkill>(context.scene()));
//   }
//
// The ABI version is a data symbol, not a function, so that the loader can refuse a plugin
// built against other headers without running any of its code. The entry point adds the
// plugin's skills through `context` and returns 0; any other value, an exception, or a skill
// text that already exists rejects the whole plugin (none of its skills stay registered).
//
// A plugin is C++ compiled against these headers with the same compiler and flags as the
// core: Skill and PluginContext cross the boundary as C++ objects, which is what the version
// number guards. It does not link saycan_skills or saycan_sim; their functions (Execution,
// attributes_of, the simulated robot) resolve from the executable that loads it, which is
// linked with its symbols exported (ENABLE_EXPORTS).
#pragma once

#include "skills/skill.hpp"

#include <memory>
#include <string_view>

// Raise it whenever Skill, GoalDescriptor, PluginContext or anything they expose changes layout.
#define SAYCAN_SKILL_PLUGIN_ABI 2

#define SAYCAN_SKILL_PLUGIN_EXPORT __attribute__((visibility("default")))

// The two entry points around a registration body that takes `PluginContext& context_name`
// (as BehaviorTree.CPP's BT_REGISTER_NODES does for node plugins). The body returns nothing:
// an exception it lets out rejects the plugin, as a non-zero return would.
#define SAYCAN_SKILL_PLUGIN(context_name)                                                 \
  static void saycan_plugin_register_skills(saycan::skills::PluginContext& context_name); \
  extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI;                 \
  extern "C" int saycan_register_skills(saycan::skills::PluginContext* saycan_context) {  \
    saycan_plugin_register_skills(*saycan_context);                                       \
    return 0;                                                                             \
  }                                                                                       \
  static void saycan_plugin_register_skills(saycan::skills::PluginContext& context_name)

namespace saycan::skills {

class SkillRegistry;

// What a plugin sees while it registers: the scene, to build skills for its objects and
// locations, and the skills registered so far (built-in ones and earlier plugins'), to find
// names and compose; it adds through the context only, so that registration is all or nothing.
class PluginContext {
 public:
  virtual const sim::Scene& scene() const = 0;
  virtual const SkillRegistry& registry() const = 0;
  // Throws std::invalid_argument for a skill without a text or with one that already exists;
  // the plugin is then rejected even if it catches that.
  virtual void add(std::shared_ptr<const Skill> skill) = 0;

 protected:
  ~PluginContext() = default;  // the loader owns it; a plugin never deletes it
};

}  // namespace saycan::skills

extern "C" {
SAYCAN_SKILL_PLUGIN_EXPORT extern const int saycan_skill_plugin_abi;
SAYCAN_SKILL_PLUGIN_EXPORT int saycan_register_skills(saycan::skills::PluginContext* context);
}
