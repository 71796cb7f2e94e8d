find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(sim_tests
  sim/robot_model_test.cpp
)
target_link_libraries(sim_tests PRIVATE saycan_sim GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
