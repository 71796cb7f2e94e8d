# The SDK for skill authors: `cmake --install` puts the headers a skill plugin compiles against,
# the `saycan` executable that loads plugins (and provides the core's functions to them, see
# skills/skill_plugin.h) and a CMake package, so that a plugin outside this tree builds with
#
#   find_package(saycan 0.1 REQUIRED)
#   add_library(my_skill MODULE my_skill.cpp)
#   target_link_libraries(my_skill PRIVATE saycan::skills)
#
# Exported: saycan::skills (the plugin interface: headers and their dependencies' include
# folders, no code) and saycan::saycan (the executable).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SAYCAN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/saycan")

# The public headers: a plugin's skill includes skills/ and, through it, sim/.
foreach(part sim skills)
  install(DIRECTORY "${SAYCAN_SOURCE_ROOT}/${part}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/saycan/${part}"
    FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
endforeach()

install(TARGETS saycan_skill_plugin_api saycan EXPORT saycanTargets
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(EXPORT saycanTargets NAMESPACE saycan:: DESTINATION "${SAYCAN_INSTALL_CMAKEDIR}")

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/saycanConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/saycanConfig.cmake" INSTALL_DESTINATION "${SAYCAN_INSTALL_CMAKEDIR}")
# Until 1.0 a minor version may change the plugin ABI.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/saycanConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/saycanConfig.cmake" "${PROJECT_BINARY_DIR}/saycanConfigVersion.cmake"
  DESTINATION "${SAYCAN_INSTALL_CMAKEDIR}")
