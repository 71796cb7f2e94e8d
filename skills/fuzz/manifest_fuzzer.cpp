// libFuzzer entry for skill manifests, composed over the kitchen's built-in skills: any input
// must either load or be refused with a ManifestError; the skills of a manifest that loads
// have their ideal effects applied, which walks every composite to its last step.
#include "sim/fuzz/fuzz_input_file.hpp"
#include "sim/scene.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/skill_manifest.hpp"

namespace {

const saycan::skills::SkillRegistry& builtin() {
  static const saycan::sim::Scene scene = saycan::sim::Scene::load(SAYCAN_FUZZ_MODELS_DIR "/scenes/kitchen.json");
  static const saycan::skills::SkillRegistry registry = [] {
    saycan::skills::SkillRegistry r;
    saycan::skills::register_builtin_skills(r, scene);
    return r;
  }();
  return registry;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  saycan::skills::SkillRegistry registry = builtin();
  try {
    saycan::skills::load_manifest(saycan::fuzz::input_file(data, size, "manifest.json"), registry);
  } catch (const saycan::skills::ManifestError&) {
    return 0;
  }
  for (std::size_t i = builtin().size(); i < registry.size(); ++i) {
    saycan::sim::SymbolicState state;
    (void)registry.entries()[i].skill->apply_ideal(state);
  }
  return 0;
}
