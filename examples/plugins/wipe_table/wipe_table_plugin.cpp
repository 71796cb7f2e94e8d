// The plugin's entry point: one "wipe the table" skill, when the scene has a table to wipe
// and a sponge to wipe it with; a scene without them gets no skill rather than a broken one.
#include "skills/skill_plugin.h"
#include "wipe_table_skill.hpp"

namespace {

const saycan::sim::Location* table_of(const saycan::sim::Scene& scene) {
  for (const auto& l : scene.locations()) {
    if (l.name == "table" && l.surface) return &l;
  }
  return nullptr;
}

const saycan::sim::SceneObject* sponge_of(const saycan::sim::Scene& scene) {
  for (const auto& o : scene.objects()) {
    if (o.name == "sponge") return &o;
  }
  return nullptr;
}

}  // namespace

SAYCAN_SKILL_PLUGIN(context) {
  const auto* table = table_of(context.scene());
  const auto* sponge = sponge_of(context.scene());
  if (table != nullptr && sponge != nullptr)
    context.add(std::make_shared<saycan::examples::WipeTableSkill>(*table, *sponge));
}
