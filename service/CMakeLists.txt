# saycan_service: the DDS service and its clients, over a small RAII layer on the Cyclone DDS C
# API (dds/). The only part that knows DDS.
add_library(saycan_service
  topics.cpp
)
target_include_directories(saycan_service PUBLIC ${SAYCAN_SOURCE_ROOT})
target_link_libraries(saycan_service PUBLIC saycan_idl)

# The saycan command line.
add_executable(saycan
  main.cpp
  cli.cpp
  world_loading.cpp
  motion_demo_command.cpp
  skills_command.cpp
  bench_motion_command.cpp
  bench_skills_command.cpp
  bench_lm_command.cpp
  world_command.cpp
  collect_command.cpp
  train_affordance_command.cpp
  eval_affordance_command.cpp
  learn_skill_command.cpp
  tokenize_command.cpp
  planner_loading.cpp
  run_command.cpp
  eval_command.cpp
  eval_lm_command.cpp
)
target_link_libraries(saycan PRIVATE saycan_sim saycan_skills saycan_affordance saycan_bench saycan_lm saycan_planner)

# Skill plugins resolve the core's functions from this executable (see skills/skill_plugin.h).
set_target_properties(saycan PROPERTIES ENABLE_EXPORTS ON)
