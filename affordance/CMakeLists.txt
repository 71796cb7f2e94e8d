# saycan_affordance: UVFA value functions V(s, g) = σ(φ(s)·ψ(g) + b). The learning core here
# (MLP, Adam, the two-stream model, training, metrics, the model and rollout files) knows of
# robots only which one made the data and is driven (sim/robot_identity.hpp): states and goals
# are float feature vectors. Feature extraction and rollout collection over skills/ and sim/
# join this library.
set(SAYCAN_AFFORDANCE_SOURCES
  mlp.cpp
  adam.cpp
  dataset.cpp
  uvfa_model.cpp
  metrics.cpp
  trainer.cpp
  layout_compare.cpp
  model_file.cpp
  model_robot.cpp
  rollout_file.cpp
  features.cpp
  rollout_collector.cpp
  affordance_scorer.cpp
  learned_skill.cpp
)
add_library(saycan_affordance ${SAYCAN_AFFORDANCE_SOURCES})
target_include_directories(saycan_affordance PUBLIC ${SAYCAN_SOURCE_ROOT})
target_link_libraries(saycan_affordance PUBLIC Eigen3::Eigen saycan_skills PRIVATE nlohmann_json::nlohmann_json)

# Micro-benchmarks of inference (Google Benchmark): scoring every skill at one state.
find_package(benchmark REQUIRED)
add_executable(affordance_micro_bench micro/affordance_micro_bench.cpp)
target_link_libraries(affordance_micro_bench PRIVATE saycan_affordance benchmark::benchmark)

# libFuzzer targets for the files this part reads (scripts/fuzz; seeds in fuzz/corpus/).
if(SAYCAN_BUILD_FUZZERS)
  saycan_add_fuzzer(uvfa_fuzzer SOURCES fuzz/uvfa_fuzzer.cpp LIBRARIES saycan_affordance)
  saycan_add_fuzzer(rollout_fuzzer SOURCES fuzz/rollout_fuzzer.cpp LIBRARIES saycan_affordance)
endif()
