// libFuzzer entry for success predicates, over the kitchen's names: any input must either
// parse or be refused (a BenchmarkError, or a SimError or nlohmann's exception for text that
// is no JSON); a predicate that parses is judged on the kitchen's initial state.
#include "planner/benchmark_error.hpp"
#include "planner/benchmark_file.hpp"
#include "planner/success_predicate.hpp"
#include "sim/json_reader.hpp"

#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const saycan::sim::Scene scene = saycan::sim::Scene::load(SAYCAN_FUZZ_MODELS_DIR "/scenes/kitchen.json");
  static const saycan::sim::SymbolicState initial = saycan::planner::scene_state(scene);
  nlohmann::json json;
  try {
    json = saycan::sim::parse_json(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const saycan::sim::NotJsonError&) {
    return 0;
  }
  try {
    const auto predicate = saycan::planner::SuccessPredicate::parse(saycan::sim::JsonReader(json, "predicate"), scene);
    (void)predicate.holds(initial, {"done"});
  } catch (const saycan::planner::BenchmarkError&) {
  }
  return 0;
}
