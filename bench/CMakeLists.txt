# saycan_bench: the benchmarks behind `saycan bench ...`.
add_library(saycan_bench statistics.cpp motion_benchmark.cpp skill_benchmark.cpp lm_benchmark.cpp decision_benchmark.cpp)
target_link_libraries(saycan_bench PUBLIC saycan_sim saycan_skills saycan_lm saycan_affordance saycan_planner nlohmann_json::nlohmann_json)

# Micro-benchmarks of the inner loops, with Google Benchmark.
find_package(benchmark REQUIRED)
add_executable(motion_micro_bench micro/motion_micro_bench.cpp)
target_link_libraries(motion_micro_bench PRIVATE saycan_sim benchmark::benchmark)

# The llama.cpp peer program, when a peer build is given (see bench/peer/CMakeLists.txt).
if(SAYCAN_PEER_DIR)
  add_subdirectory(peer)
endif()

# The skills plugged in after training, for the instruction benchmark (bench/plugins/).
add_subdirectory(plugins)
