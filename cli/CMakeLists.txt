# The saycan command line: the argument layer, the loaders that turn options into a robot, a
# scene, skills and models, and one file per command in commands/; a library, so that the tests
# read the table of commands, and main.cpp the executable.
add_library(saycan_cli STATIC
  cli.cpp
  option.cpp
  command_table.cpp
  figure_floors.cpp
  world_loading.cpp
  planner_loading.cpp
  plugin_vetting.cpp
  text_table.cpp
  service_query.cpp
  commands/motion_demo_command.cpp
  commands/skills_command.cpp
  commands/plugin_check_command.cpp
  commands/bench_motion_command.cpp
  commands/bench_skills_command.cpp
  commands/bench_lm_command.cpp
  commands/world_command.cpp
  commands/collect_command.cpp
  commands/train_affordance_command.cpp
  commands/eval_affordance_command.cpp
  commands/learn_skill_command.cpp
  commands/serve_command.cpp
  commands/send_command.cpp
  commands/scores_command.cpp
  commands/status_command.cpp
  commands/cancel_command.cpp
  commands/reload_command.cpp
  commands/security_command.cpp
  commands/bench_service_command.cpp
  commands/bench_soak_command.cpp
  commands/bench_decision_command.cpp
  commands/tokenize_command.cpp
  commands/run_command.cpp
  commands/eval_command.cpp
  commands/eval_lm_command.cpp
  commands/dashboard_command.cpp
  commands/robot_setup_command.cpp
)
target_include_directories(saycan_cli PUBLIC ${SAYCAN_SOURCE_ROOT})
target_link_libraries(saycan_cli PUBLIC saycan_sim saycan_skills saycan_affordance saycan_bench saycan_lm saycan_planner saycan_service saycan_dashboard)

add_executable(saycan main.cpp)
target_link_libraries(saycan PRIVATE saycan_cli)

# Skill plugins resolve the core's functions from this executable (see skills/skill_plugin.h).
# The binary stays at build/<preset>/service/saycan, where the scripts, tools and docs run it
# and where `saycan bench lm` finds llama_peer beside it.
set_target_properties(saycan PROPERTIES ENABLE_EXPORTS ON
  RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/service")
