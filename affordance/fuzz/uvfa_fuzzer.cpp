// libFuzzer entry for the .uvfa model reader: any input must either load or be refused with a
// ModelFileError; a model that loads computes a value for an all-zero state and goal.
#include "affordance/model_file.hpp"
#include "sim/fuzz/fuzz_input_file.hpp"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto file = saycan::affordance::read_model_file(saycan::fuzz::input_file(data, size, "model.uvfa"));
    const auto& model = file.model;
    const std::vector<float> state(static_cast<std::size_t>(model.state_dim())),
        goal(static_cast<std::size_t>(model.goal_dim()));
    (void)model.value(model.embed_state(state.data()), model.embed_goal(goal.data()));
  } catch (const saycan::affordance::ModelFileError&) {
  }
  return 0;
}
