// libFuzzer entry for the rollout file reader: any input must either read (up to its last
// whole record) or be refused with a RolloutFileError; what reads is summed, so that every
// record's values are touched.
#include "affordance/rollout_file.hpp"
#include "sim/fuzz/fuzz_input_file.hpp"

namespace {
volatile float g_sink;  // keeps the sums observable
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const saycan::affordance::RolloutReader reader(saycan::fuzz::input_file(data, size, "rollouts.bin"));
    const auto& d = reader.dataset();
    g_sink = d.states.sum() + d.goals.sum() + d.labels.sum() + static_cast<float>(reader.records());
  } catch (const saycan::affordance::RolloutFileError&) {
  }
  return 0;
}
