# The skills plugged in after training, for the instruction benchmark's class 11 (plugged_direct,
# plugged_paraphrased): the household plugin's five skills and the example's wipe_table, in one
# ready directory, ${CMAKE_BINARY_DIR}/bench/plugins (`saycan eval bench/wild_plugged.jsonl
# --plugins build/default/bench/plugins`).
set(SAYCAN_BENCH_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}")
add_subdirectory(household)
add_custom_target(bench_plugins ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:wipe_table> "${SAYCAN_BENCH_PLUGIN_DIR}/wipe_table.so"
  COMMENT "Putting wipe_table.so beside household.so in ${SAYCAN_BENCH_PLUGIN_DIR}")
add_dependencies(bench_plugins household wipe_table)
