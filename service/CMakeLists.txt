# saycan_service: the DDS service and its clients, over a small RAII layer on the Cyclone DDS C
# API (dds/). The only part that knows DDS.
add_library(saycan_service
  topics.cpp
  messages.cpp
  wire.cpp
  message_json.cpp
  terminal_text.cpp
  request_id.cpp
  service_client.cpp
  send_instruction.cpp
  request_queue.cpp
  host_name.cpp
  log_directory_lock.cpp
  run_log.cpp
  robot_claim.cpp
  planning_service.cpp
  serve_process.cpp
  service_benchmark.cpp
  service_soak.cpp
)
target_include_directories(saycan_service PUBLIC ${SAYCAN_SOURCE_ROOT})
target_link_libraries(saycan_service PUBLIC saycan_idl saycan_planner saycan_bench)

# The saycan command line.
add_executable(saycan
  main.cpp
  cli.cpp
  figure_floors.cpp
  world_loading.cpp
  motion_demo_command.cpp
  skills_command.cpp
  plugin_check_command.cpp
  plugin_vetting.cpp
  bench_motion_command.cpp
  bench_skills_command.cpp
  bench_lm_command.cpp
  world_command.cpp
  collect_command.cpp
  train_affordance_command.cpp
  eval_affordance_command.cpp
  learn_skill_command.cpp
  text_table.cpp
  serve_command.cpp
  send_command.cpp
  scores_command.cpp
  status_command.cpp
  service_query.cpp
  cancel_command.cpp
  bench_service_command.cpp
  bench_soak_command.cpp
  tokenize_command.cpp
  planner_loading.cpp
  run_command.cpp
  eval_command.cpp
  eval_lm_command.cpp
)
target_link_libraries(saycan PRIVATE saycan_sim saycan_skills saycan_affordance saycan_bench saycan_lm saycan_planner saycan_service)

# Skill plugins resolve the core's functions from this executable (see skills/skill_plugin.h).
set_target_properties(saycan PROPERTIES ENABLE_EXPORTS ON)
