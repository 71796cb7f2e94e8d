// The household plugin's entry point: five skills the language model was not trained on, each
// registered when the scene has what it acts on (a scene without a user gets no wave), so that
// another scene gets fewer skills rather than broken ones.
#include "empty_trash_can_skill.hpp"
#include "shake_skill.hpp"
#include "skills/skill_plugin.h"
#include "sweep_skill.hpp"
#include "wave_skill.hpp"
#include "weigh_skill.hpp"

namespace {

using saycan::sim::Scene;

const saycan::sim::Location* location_of(const Scene& scene, const std::string& name) {
  for (const auto& l : scene.locations()) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

const saycan::sim::SceneObject* object_of(const Scene& scene, const std::string& name) {
  for (const auto& o : scene.objects()) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

// The furniture of a location that is one upright cylinder, as a trash can is.
const saycan::sim::Furniture* can_of(const Scene& scene, const std::string& name) {
  for (const auto& f : scene.furniture()) {
    if (f.name == name && f.shapes.size() == 1 && f.shapes.front().shape.kind == saycan::sim::Shape::Kind::Cylinder)
      return &f;
  }
  return nullptr;
}

}  // namespace

extern "C" const int saycan_skill_plugin_abi = SAYCAN_SKILL_PLUGIN_ABI;

extern "C" int saycan_register_skills(saycan::skills::PluginContext* context) {
  using namespace saycan::household;
  const Scene& scene = context->scene();
  const auto* trash = location_of(scene, "trash can");
  const auto* can = can_of(scene, "trash can");
  if (trash != nullptr && can != nullptr) context->add(std::make_shared<EmptyTrashCanSkill>(*trash, *can));
  if (const auto* user = location_of(scene, "user")) context->add(std::make_shared<WaveSkill>(*user));
  if (const auto* bottle = object_of(scene, "water bottle")) context->add(std::make_shared<ShakeSkill>(*bottle));
  if (const auto* orange = object_of(scene, "orange")) context->add(std::make_shared<WeighSkill>(*orange));
  context->add(std::make_shared<SweepSkill>());
  return 0;
}
