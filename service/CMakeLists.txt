# The saycan command line (and, later, the DDS service it runs).
add_executable(saycan
  main.cpp
  cli.cpp
  world_loading.cpp
  motion_demo_command.cpp
  skills_command.cpp
  bench_motion_command.cpp
  bench_skills_command.cpp
  world_command.cpp
  collect_command.cpp
  train_affordance_command.cpp
  eval_affordance_command.cpp
  learn_skill_command.cpp
)
target_link_libraries(saycan PRIVATE saycan_sim saycan_skills saycan_affordance saycan_bench)

# Skill plugins resolve the core's functions from this executable (see skills/skill_plugin.h).
set_target_properties(saycan PROPERTIES ENABLE_EXPORTS ON)
