// libFuzzer entry for instruction benchmark files (JSON lines), over the kitchen: any input
// must either be read or be refused with a BenchmarkError; the instructions of a file that
// reads have their initial states built and their predicates judged on them.
#include "planner/benchmark_error.hpp"
#include "planner/benchmark_file.hpp"
#include "sim/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const saycan::sim::Scene scene = saycan::sim::Scene::load(SAYCAN_FUZZ_MODELS_DIR "/scenes/kitchen.json");
  static const saycan::sim::SymbolicState start = saycan::planner::scene_state(scene);
  try {
    for (const auto& b : saycan::planner::read_benchmark(saycan::fuzz::input_file(data, size, "bench.jsonl"), scene)) {
      (void)b.success.holds(saycan::planner::initial_state(b.initial, start));
    }
  } catch (const saycan::planner::BenchmarkError&) {
  }
  return 0;
}
