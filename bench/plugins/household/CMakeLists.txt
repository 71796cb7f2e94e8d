add_library(household MODULE
  household_plugin.cpp
  stance.cpp
  arm_swing.cpp
  come_to_rest.cpp
  wave_skill.cpp
  shake_skill.cpp
  weigh_skill.cpp
  sweep_skill.cpp
  empty_trash_can_skill.cpp)
target_link_libraries(household PRIVATE saycan_skill_plugin_api)
set_target_properties(household PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${SAYCAN_BENCH_PLUGIN_DIR}")
configure_file(household.phrasings "${SAYCAN_BENCH_PLUGIN_DIR}/household.phrasings" COPYONLY)
