# The wipe_table skill plugin, a project of its own built against an installed saycan:
#
#   cmake -S examples/plugins/wipe_table -B build/wipe_table -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build/wipe_table && saycan skills --plugins build/wipe_table/plugins
#
# Inside the saycan tree (add_subdirectory from examples/) saycan::skills is the tree's own
# target, so the tests load it from this build. Either way the plugin lands in
# ${CMAKE_BINARY_DIR}/plugins/ beside the example manifest, a directory to give as it is:
# `saycan skills --plugins build/default/plugins`.
cmake_minimum_required(VERSION 3.25)
project(wipe_table LANGUAGES CXX)

if(NOT TARGET saycan::skills)
  find_package(saycan 0.1 REQUIRED)
endif()

set(WIPE_TABLE_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
add_library(wipe_table MODULE wipe_table_skill.cpp wipe_table_plugin.cpp)
target_link_libraries(wipe_table PRIVATE saycan::skills)
set_target_properties(wipe_table PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${WIPE_TABLE_PLUGIN_DIR}")
configure_file(throw_away.json "${WIPE_TABLE_PLUGIN_DIR}/throw_away.json" COPYONLY)
# Requests the skill answers, for `saycan learn-skill` to teach the language model its words.
configure_file(wipe_table.phrasings "${WIPE_TABLE_PLUGIN_DIR}/wipe_table.phrasings" COPYONLY)
