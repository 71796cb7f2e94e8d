# saycan_skills: the skill interface, the built-in families, the registry, plugins and manifests.
add_library(saycan_skills
  skill.cpp
  skill_registry.cpp
  kitchen_layout.cpp
  execution.cpp
  navigation_skills.cpp
  pick_skill.cpp
  put_down_skill.cpp
  drawer_skill.cpp
  builtin_skills.cpp
  composite_skill.cpp
  json_lines.cpp
  skill_manifest.cpp
  elf_check.cpp
  skill_phrasings.cpp
  shared_library.cpp
  plugin_loader.cpp
  skill_sampler.cpp
)
target_link_libraries(saycan_skills PUBLIC saycan_sim PRIVATE ${CMAKE_DL_LIBS})

# What a skill plugin (a MODULE library) compiles against: the headers of the skills and the
# simulation, without their code, which the loading executable exports (see skill_plugin.h).
# Plugins link it as saycan::skills, in this tree and from the installed package alike.
add_library(saycan_skill_plugin_api INTERFACE)
add_library(saycan::skills ALIAS saycan_skill_plugin_api)
set_target_properties(saycan_skill_plugin_api PROPERTIES EXPORT_NAME skills)
target_include_directories(saycan_skill_plugin_api INTERFACE
  $<BUILD_INTERFACE:${SAYCAN_SOURCE_ROOT}> "$<BUILD_INTERFACE:${OMPL_INCLUDE_DIRS}>"
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/saycan>
  $<TARGET_PROPERTY:fcl,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(saycan_skill_plugin_api INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_features(saycan_skill_plugin_api INTERFACE cxx_std_20)

# libFuzzer targets for the files this part reads (scripts/fuzz; seeds in fuzz/corpus/).
if(SAYCAN_BUILD_FUZZERS)
  saycan_add_fuzzer(manifest_fuzzer SOURCES fuzz/manifest_fuzzer.cpp LIBRARIES saycan_skills)
  saycan_add_fuzzer(phrasings_fuzzer SOURCES fuzz/phrasings_fuzzer.cpp LIBRARIES saycan_skills)
endif()
