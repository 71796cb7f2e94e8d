# The wipe_table skill plugin. It lands in ${CMAKE_BINARY_DIR}/plugins/ beside the example
# manifest, so that directory can be given as it is: `saycan skills --plugins build/default/plugins`.
set(SAYCAN_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
add_library(wipe_table MODULE wipe_table_skill.cpp wipe_table_plugin.cpp)
target_link_libraries(wipe_table PRIVATE saycan_skill_plugin_api)
set_target_properties(wipe_table PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${SAYCAN_PLUGIN_DIR}")
configure_file(throw_away.json "${SAYCAN_PLUGIN_DIR}/throw_away.json" COPYONLY)
