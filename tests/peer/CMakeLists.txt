# Held against llama.cpp: the llama_peer program (bench/peer) on the same models and tokens as
# our engine. CTest label `peer`, run by scripts/peer-check; only in a build configured with
# SAYCAN_PEER_DIR. The random models' vocabularies come from ../shared beside the checkout.
file(GLOB PEER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(peer_tests ${PEER_TEST_SOURCES})
target_link_libraries(peer_tests PRIVATE saycan_lm saycan_bench nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(peer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(peer_tests PRIVATE SAYCAN_LLAMA_PEER="$<TARGET_FILE:llama_peer>"
  SAYCAN_LLAMA_QUANTIZE="${SAYCAN_PEER_DIR}/build/bin/llama-quantize"
  SAYCAN_SHARED_DIR="${LM_CHECKOUT_PARENT}/shared" SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
add_dependencies(peer_tests llama_peer)
gtest_discover_tests(peer_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "peer." PROPERTIES LABELS peer)
