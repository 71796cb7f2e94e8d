# saycan_planner: the SayCan loop over the language model, the affordance model and the
# skills, and the instruction benchmark: its files, success predicates and the symbolic oracle
# that finds the correct plans.
add_library(saycan_planner
  scene_names.cpp
  success_predicate.cpp
  json_lines_file.cpp
  benchmark_file.cpp
  oracle.cpp
  mode.cpp
  instruction.cpp
  spelling.cpp
  prompt.cpp
  failure_memory.cpp
  score_table.cpp
  run_result.cpp
  run_json.cpp
  step_text.cpp
  html_text.cpp
  kitchen_drawing.cpp
  score_bars.cpp
  run_html.cpp
  request_context.cpp
  relevance.cpp
  prompt_format.cpp
  output_row_fit.cpp
  phrasing_adaptation.cpp
  learned_words_json.cpp
  learned_words.cpp
  planner.cpp
  benchmark_run.cpp
)
target_include_directories(saycan_planner PUBLIC ${SAYCAN_SOURCE_ROOT})
target_link_libraries(saycan_planner PUBLIC saycan_skills saycan_affordance saycan_lm nlohmann_json::nlohmann_json)

# libFuzzer targets for the files this part reads (scripts/fuzz; seeds in fuzz/corpus/). They
# compile the sources of the readers themselves, so that the fuzz build compiles neither the
# language model nor the affordance model for them (the words file needs only lm/'s output rows).
if(SAYCAN_BUILD_FUZZERS)
  foreach(fuzzer predicate benchmark)
    saycan_add_fuzzer(${fuzzer}_fuzzer SOURCES fuzz/${fuzzer}_fuzzer.cpp scene_names.cpp success_predicate.cpp json_lines_file.cpp benchmark_file.cpp
      LIBRARIES saycan_skills nlohmann_json::nlohmann_json)
  endforeach()
  saycan_add_fuzzer(words_fuzzer SOURCES fuzz/words_fuzzer.cpp learned_words_json.cpp ${SAYCAN_SOURCE_ROOT}/lm/output_rows.cpp
    LIBRARIES saycan_sim nlohmann_json::nlohmann_json)
endif()
