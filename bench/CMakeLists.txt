# saycan_bench: the benchmarks behind `saycan bench ...`.
add_library(saycan_bench motion_benchmark.cpp)
target_link_libraries(saycan_bench PUBLIC saycan_sim)
