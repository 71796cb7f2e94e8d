// libFuzzer entry for the .uvfa model reader: any input must either load or be refused with a
// ModelFileError; a model that loads computes a value for an all-zero state and goal, has its
// layout compared with the kitchen's and its learned embeddings read, as loading it does.
#include "affordance/layout_compare.hpp"
#include "affordance/learned_skill.hpp"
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
    (void)saycan::affordance::describe_layout_difference(file.layout, R"({"state": [], "goal": {"family": 6}})");
    (void)saycan::affordance::learned_embeddings(file.metadata);
    (void)saycan::affordance::with_learned_embedding(file.metadata, "wipe the table", Eigen::VectorXf::Zero(4));
  } catch (const saycan::affordance::ModelFileError&) {
  }
  return 0;
}
