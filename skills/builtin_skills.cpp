#include "skills/builtin_skills.hpp"

#include "skills/drawer_skill.hpp"
#include "skills/navigation_skills.hpp"
#include "skills/pick_skill.hpp"
#include "skills/put_down_skill.hpp"

namespace saycan::skills {

void register_builtin_skills(SkillRegistry& registry, const sim::Scene& scene) {
  const auto layout = KitchenLayout::of(scene);
  const std::string origin = "built-in";
  for (const auto& o : scene.objects()) registry.add(std::make_shared<FindSkill>(o, layout), origin);
  for (const auto& l : scene.locations()) registry.add(std::make_shared<GoToSkill>(l), origin);
  for (const auto& o : scene.objects()) registry.add(std::make_shared<PickSkill>(o, layout), origin);
  for (const auto& o : scene.objects()) registry.add(std::make_shared<PutDownSkill>(o, layout), origin);
  for (const auto& d : scene.drawers()) {
    registry.add(std::make_shared<DrawerSkill>(d, scene.location(d.location), true), origin);
    registry.add(std::make_shared<DrawerSkill>(d, scene.location(d.location), false), origin);
  }
  registry.add(std::make_shared<DoneSkill>(), origin);
}

}  // namespace saycan::skills
