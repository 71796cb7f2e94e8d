# The skills plugged in after training, for the instruction benchmark's class 11 (plugged_direct,
# plugged_paraphrased): the household plugin's five skills and the example's wipe_table, in one
# ready directory, ${CMAKE_BINARY_DIR}/bench/plugins (`saycan eval bench/wild_plugged.jsonl
# --plugins build/default/bench/plugins`).
set(SAYCAN_BENCH_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}")
add_subdirectory(household)
add_custom_target(bench_plugins ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:wipe_table> "${SAYCAN_BENCH_PLUGIN_DIR}/wipe_table.so"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${SAYCAN_SOURCE_ROOT}/examples/plugins/wipe_table/wipe_table.phrasings"
          "${SAYCAN_BENCH_PLUGIN_DIR}/wipe_table.phrasings"
  COMMENT "Putting wipe_table.so beside household.so in ${SAYCAN_BENCH_PLUGIN_DIR}")
add_dependencies(bench_plugins household wipe_table)
# The plugged-in skills' words for the shipped language model, learned from their phrasings
# (`saycan learn-skill --words-only`, a minute or two), so that the ready directory plans with them.
set(SAYCAN_BENCH_PLUGIN_WORDS "${SAYCAN_BENCH_PLUGIN_DIR}/saycan-lm.words")
add_custom_command(OUTPUT "${SAYCAN_BENCH_PLUGIN_WORDS}"
  COMMAND saycan learn-skill "wipe the table" --plugins "${SAYCAN_BENCH_PLUGIN_DIR}" --words-only --quiet
  DEPENDS saycan household wipe_table "${SAYCAN_SOURCE_ROOT}/models/saycan-lm.gguf"
          "${CMAKE_CURRENT_SOURCE_DIR}/household/household.phrasings"
          "${SAYCAN_SOURCE_ROOT}/examples/plugins/wipe_table/wipe_table.phrasings"
  COMMENT "Learning the bench plugins' words for models/saycan-lm.gguf"
  VERBATIM)
add_custom_target(bench_plugin_words ALL DEPENDS "${SAYCAN_BENCH_PLUGIN_WORDS}")
add_dependencies(bench_plugin_words bench_plugins)
