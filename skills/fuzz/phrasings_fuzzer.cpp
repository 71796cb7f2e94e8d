// libFuzzer entry for phrasings files, over the kitchen's built-in skills: any text must either
// parse or be refused with a PhrasingsError; the phrasings of a text that parses name registered
// skills and keep within the limits. The text is parsed from the bytes: reading the file in front
// of it is the bounded read of every reader (sim/regular_file.hpp), which the other targets fuzz.
#include "sim/scene.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/skill_phrasings.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const saycan::sim::Scene scene = saycan::sim::Scene::load(SAYCAN_FUZZ_MODELS_DIR "/scenes/kitchen.json");
  static const saycan::skills::SkillRegistry registry = [] {
    saycan::skills::SkillRegistry r;
    saycan::skills::register_builtin_skills(r, scene);
    return r;
  }();
  namespace skills = saycan::skills;
  try {
    const auto phrasings =
        skills::parse_phrasings(std::string(reinterpret_cast<const char*>(data), size), "fuzz.phrasings", registry);
    if (phrasings.size() > skills::kPhrasedSkills) __builtin_trap();
    for (const auto& p : phrasings) {
      if (registry.find(p.skill) == nullptr || p.requests.empty() || p.requests.size() > skills::kPhrasingsPerSkill)
        __builtin_trap();
      for (const auto& r : p.requests) {
        if (r.empty() || r.size() > skills::kPhrasingBytes) __builtin_trap();
      }
    }
  } catch (const skills::PhrasingsError&) {
  }
  return 0;
}
