// libFuzzer entry for the scene reader: any input must either load or be refused with a
// SimError; a scene that loads has its symbolic reading of every object looked up.
#include "sim/error.hpp"
#include "sim/fuzz/fuzz_input_file.hpp"
#include "sim/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto scene = saycan::sim::Scene::load(saycan::fuzz::input_file(data, size, "scene.json"));
    for (const auto& object : scene.objects()) (void)object.footprint(0.5);
  } catch (const saycan::sim::SimError&) {
  }
  return 0;
}
