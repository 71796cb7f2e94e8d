find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per part; a test file is picked up by its name, *_test.cpp. Every binary sees
# tests/ so that the parts share the helpers in tests/support/.
file(GLOB SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*_test.cpp)
add_executable(sim_tests ${SIM_TEST_SOURCES})
target_link_libraries(sim_tests PRIVATE saycan_sim GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
target_include_directories(sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)

# The saycan command line, run as a user would.
add_test(NAME saycan_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/saycan_cli_test.sh $<TARGET_FILE:saycan>
  $<TARGET_FILE_DIR:wipe_table> $<TARGET_FILE_DIR:test_plugin_wrong_abi>)

# saycan plugin-check, and a plugin whose loading crashes skipped by the commands.
add_test(NAME plugin_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plugin_check_test.sh $<TARGET_FILE:saycan>
  $<TARGET_FILE_DIR:wipe_table> $<TARGET_FILE_DIR:test_plugin_crashing_entry>)
# The command line's options and every command's --help, --min's floors on the figures, and
# which affordance model a command loads for its robot, without running a command.
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
add_executable(cli_tests ${CLI_TEST_SOURCES})
target_link_libraries(cli_tests PRIVATE saycan_cli GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "cli.")

# The dashboard's parts without a network: addresses, tokens, bodies, the event stream, the
# robots' state; and in a real browser against real services (below).
file(GLOB DASHBOARD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/*_test.cpp)
add_executable(dashboard_tests ${DASHBOARD_TEST_SOURCES})
target_link_libraries(dashboard_tests PRIVATE saycan_dashboard GTest::gtest_main PkgConfig::HTTPLIB)
target_compile_definitions(dashboard_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
gtest_discover_tests(dashboard_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "dashboard."
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml")
# What the dashboard's figures are measured over: robots' traffic on the wire (dashboard_figures.py).
add_executable(dashboard_traffic dashboard/traffic_publisher.cpp)
target_link_libraries(dashboard_traffic PRIVATE saycan_service)
add_test(NAME dashboard_browser COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/browser_test.py $<TARGET_FILE:saycan>
  ${SAYCAN_SOURCE_ROOT}/models/saycan-lm.gguf 131 ${CMAKE_CURRENT_BINARY_DIR}/dashboard)
set_tests_properties(dashboard_browser PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
  ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml")
# On a DDS Security domain the dashboard acts with its identity: an operator's sends, an observer's may not.
add_test(NAME dashboard_secured COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/secured_test.py $<TARGET_FILE:saycan>
  ${SAYCAN_SOURCE_ROOT}/models/saycan-lm.gguf 134)
set_tests_properties(dashboard_secured PROPERTIES TIMEOUT 300
  ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml")
# The dashboard's targets over 30 s of four robots' traffic (README, "Watch it in a browser"):
# a table on the page within 250 ms of its publication (p95), at most 60 MB resident, a page of
# at most 300 KB. Timed, so it has both of CTest's slots.
add_test(NAME dashboard_targets COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/dashboard_figures.py
  $<TARGET_FILE:saycan> $<TARGET_FILE:dashboard_traffic> ${SAYCAN_SOURCE_ROOT}/models/scenes/kitchen.json 132 --seconds 30 --check)
set_tests_properties(dashboard_targets PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 PROCESSORS 2
  ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml")

# The headline figures, each held to a floor just under what it measures today.
add_subdirectory(floors)

# The parts include one another only as the table of docs/architecture.md says.
add_test(NAME include_layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_include_layers.py
  ${SAYCAN_SOURCE_ROOT})

# Every C and C++ file is laid out as .clang-format says.
add_test(NAME source_format COMMAND ${SAYCAN_SOURCE_ROOT}/scripts/format-check)

# The installed SDK: a plugin built outside the tree with find_package(saycan), loaded into the
# installed `saycan serve` on a private loopback domain.
add_test(NAME installed_sdk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk/installed_sdk_test.sh ${PROJECT_BINARY_DIR}
  ${SAYCAN_SOURCE_ROOT} ${CMAKE_CXX_COMPILER} "${CMAKE_BUILD_TYPE}" 120)
set_tests_properties(installed_sdk PROPERTIES TIMEOUT 900
  ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml")

# The micro-benchmarks still run (briefly): a benchmark that no longer builds or crashes fails.
add_test(NAME motion_micro_bench_runs COMMAND motion_micro_bench --benchmark_min_time=0.01)

# The LM's training dialogues hold no benchmark instruction, word for word or as a template
# instance (skipped while there is no benchmark file).
add_test(NAME lm_training_data_excludes_benchmark
  COMMAND /usr/bin/python3 ${SAYCAN_SOURCE_ROOT}/tools/lm/check_contamination.py)
set_tests_properties(lm_training_data_excludes_benchmark PROPERTIES SKIP_RETURN_CODE 77)

# No line of a corpus of training dialogues is a benchmark instruction (bench/instructions.jsonl,
# paraphrases.jsonl, wild.jsonl): tools/lm/check_corpus_excludes.py on freshly generated dialogues,
# and on the same with one planted.
add_test(NAME lm_corpus_excludes_benchmark COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lm/corpus_excludes_test.sh $<TARGET_FILE:saycan>)

# The training dialogues' variant where the robot holds something unsaid plans as it should.
add_test(NAME lm_dialogues_unsaid_holds
  COMMAND /usr/bin/python3 ${SAYCAN_SOURCE_ROOT}/tools/lm/check_unsaid_holds.py --saycan $<TARGET_FILE:saycan>)

# The dialogues of people's requests mean what their requests say.
add_test(NAME lm_dialogues_people
  COMMAND /usr/bin/python3 ${SAYCAN_SOURCE_ROOT}/tools/lm/check_people.py --saycan $<TARGET_FILE:saycan>)

# A training stopped and resumed ends as one run straight through: without GloVe vectors, so
# that it needs only the Debian packages scripts/test installs, and with them as the recipe
# trains (each skipped without what it needs).
add_test(NAME lm_training_resumes COMMAND /usr/bin/python3 ${SAYCAN_SOURCE_ROOT}/tools/lm/check_resume.py)
add_test(NAME lm_training_resumes_with_glove
  COMMAND /usr/bin/python3 ${SAYCAN_SOURCE_ROOT}/tools/lm/check_resume.py --glove)
set_tests_properties(lm_training_resumes lm_training_resumes_with_glove PROPERTIES SKIP_RETURN_CODE 77)

# What a model file records of how it was made, and the checks that read it (skipped without torch).
add_test(NAME lm_model_provenance COMMAND /usr/bin/python3 ${SAYCAN_SOURCE_ROOT}/tools/lm/check_provenance.py)
set_tests_properties(lm_model_provenance PROPERTIES SKIP_RETURN_CODE 77)

# The default models were made by today's dialogue generator: fails when a model's recorded
# generator digest differs, skips a model that records none (made before models recorded it).
add_test(NAME lm_model_matches_generator
  COMMAND /usr/bin/python3 ${SAYCAN_SOURCE_ROOT}/tools/lm/check_generator_digest.py
    ${SAYCAN_SOURCE_ROOT}/models/saycan-lm.gguf)
set_tests_properties(lm_model_matches_generator PROPERTIES SKIP_RETURN_CODE 77)

file(GLOB SKILLS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/skills/*_test.cpp)
add_executable(skills_tests ${SKILLS_TEST_SOURCES})
target_link_libraries(skills_tests PRIVATE saycan_skills GTest::gtest_main)
target_compile_definitions(skills_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
target_include_directories(skills_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Plugins that fail to load, each in its own way; the tests put them beside the good one.
foreach(broken missing_entry wrong_abi throwing_entry failing_entry duplicate_text crashing_entry)
  add_library(test_plugin_${broken} MODULE skills/plugins/${broken}.cpp)
  target_link_libraries(test_plugin_${broken} PRIVATE saycan::skills)
  set_target_properties(test_plugin_${broken} PROPERTIES PREFIX "" OUTPUT_NAME ${broken}
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
  add_dependencies(skills_tests test_plugin_${broken})
endforeach()
add_dependencies(skills_tests wipe_table)
target_compile_definitions(skills_tests PRIVATE
  SAYCAN_PLUGIN_DIR="$<TARGET_FILE_DIR:wipe_table>"
  SAYCAN_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:test_plugin_wrong_abi>")
# The plugins resolve the core's functions from the executable that loads them.
set_target_properties(skills_tests PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(skills_tests DISCOVERY_TIMEOUT 60)

file(GLOB AFFORDANCE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/affordance/*_test.cpp)
add_executable(affordance_tests ${AFFORDANCE_TEST_SOURCES})
target_link_libraries(affordance_tests PRIVATE saycan_affordance GTest::gtest_main)
target_compile_definitions(affordance_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
target_include_directories(affordance_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(affordance_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "affordance.")
add_test(NAME affordance_micro_bench_runs COMMAND affordance_micro_bench --benchmark_min_time=0.01)

# The GGUF reader; the vocab-file tests read ../shared beside the checkout (skipped if absent).
file(GLOB LM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lm/*_test.cpp)
add_executable(lm_tests ${LM_TEST_SOURCES})
target_link_libraries(lm_tests PRIVATE saycan_lm GTest::gmock GTest::gtest_main)
target_include_directories(lm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
cmake_path(GET SAYCAN_SOURCE_ROOT PARENT_PATH LM_CHECKOUT_PARENT)
target_compile_definitions(lm_tests PRIVATE SAYCAN_SHARED_DIR="${LM_CHECKOUT_PARENT}/shared"
  SAYCAN_LM_FUZZ_CORPUS_DIR="${SAYCAN_SOURCE_ROOT}/lm/fuzz/corpus")
gtest_discover_tests(lm_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "lm.")
# Random-weight Llama/Qwen2 GGUF files with a real vocabulary, for runs against llama.cpp.
add_executable(make_random_gguf lm/make_random_gguf.cpp ${SAYCAN_SOURCE_ROOT}/cli/cli.cpp ${SAYCAN_SOURCE_ROOT}/cli/option.cpp)
target_link_libraries(make_random_gguf PRIVATE saycan_lm)
set_target_properties(make_random_gguf PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/lm")

# The DDS service over real DDS, on a private loopback domain (each test on a domain of its own):
# `saycan serve` processes, the client commands and the example C client.
file(GLOB SERVICE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/service/*_test.cpp)
add_executable(service_tests ${SERVICE_TEST_SOURCES})
target_link_libraries(service_tests PRIVATE saycan_service GTest::gtest_main)
target_include_directories(service_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(service_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models"
  SAYCAN_BINARY="$<TARGET_FILE:saycan>" SAYCAN_C_CLIENT="$<TARGET_FILE:saycan_client>"
  SAYCAN_PLUGIN_DIR="$<TARGET_FILE_DIR:wipe_table>" SAYCAN_TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:test_plugin_wrong_abi>"
  SAYCAN_BENCH_PLUGIN_DIR="$<TARGET_FILE_DIR:household>")
add_dependencies(service_tests saycan saycan_client wipe_table test_plugin_wrong_abi test_plugin_crashing_entry bench_plugin_words)
gtest_discover_tests(service_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "service."
  PROPERTIES ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml" TIMEOUT 120)
# The soak: two minutes of mixed traffic, the service killed and restarted every 50 requests;
# fails on any request lost, duplicated or without exactly one final status in the log.
add_test(NAME service_soak COMMAND saycan bench soak --minutes 2 --restart-every 50 --domain 88
  --model ${SAYCAN_SOURCE_ROOT}/models/saycan-lm.gguf)
set_tests_properties(service_soak PROPERTIES TIMEOUT 600
  ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml")
# The cost of DDS Security: the service benchmark unsecured and secured in one run. Run alone:
# its two runs are sequential, so a test sharing the cores with one of them skews the ratio.
add_test(NAME service_bench_secured COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/service/secured_bench_check.py
  $<TARGET_FILE:saycan> ${SAYCAN_SOURCE_ROOT}/models/saycan-lm.gguf 112)
set_tests_properties(service_bench_secured PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
  ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml")

# The planner and the instruction benchmark; the benchmark tests read the shipped bench/ files.
file(GLOB PLANNER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planner/*_test.cpp)
add_executable(planner_tests ${PLANNER_TEST_SOURCES})
target_link_libraries(planner_tests PRIVATE saycan_planner GTest::gtest_main)
target_compile_definitions(planner_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models"
  SAYCAN_BENCH_DIR="${SAYCAN_SOURCE_ROOT}/bench")
target_include_directories(planner_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "planner.")

# The skills plugged in for the benchmark, from the build's ready directory (bench/plugins/), and
# bench/wild_plugged.jsonl read with them.
file(GLOB BENCH_PLUGIN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_plugins/*_test.cpp)
add_executable(bench_plugin_tests ${BENCH_PLUGIN_TEST_SOURCES})
target_link_libraries(bench_plugin_tests PRIVATE saycan_planner GTest::gtest_main)
target_compile_definitions(bench_plugin_tests PRIVATE SAYCAN_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models"
  SAYCAN_BENCH_DIR="${SAYCAN_SOURCE_ROOT}/bench" SAYCAN_BENCH_PLUGIN_DIR="$<TARGET_FILE_DIR:household>")
target_include_directories(bench_plugin_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(bench_plugin_tests bench_plugins)
# The plugins resolve the core's functions from the executable that loads them.
set_target_properties(bench_plugin_tests PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(bench_plugin_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "bench_plugins.")

# Held against llama.cpp (label peer), when the build has the llama_peer program.
if(TARGET llama_peer)
  add_subdirectory(peer)
endif()

# ROS 2 compatibility without ROS 2: the committed IDL agrees with the interface package's .msg
# files, and a node of those keyless types and ROS 2's default QoS is served by `saycan serve`.
add_test(NAME ros2_msgs_idl COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros2/check_msgs_idl.py
  ${SAYCAN_SOURCE_ROOT}/ros2/saycan_msgs ${SAYCAN_SOURCE_ROOT}/idl/ros2/saycan_msgs.idl)
add_executable(ros2_wire_test ros2/ros2_wire_test.cpp)
target_link_libraries(ros2_wire_test PRIVATE saycan_idl saycan_base)
add_dependencies(ros2_wire_test saycan)
add_test(NAME ros2_wire COMMAND ros2_wire_test $<TARGET_FILE:saycan> ${SAYCAN_SOURCE_ROOT}/models/saycan-lm.gguf 151)
set_tests_properties(ros2_wire PROPERTIES TIMEOUT 180
  ENVIRONMENT "CYCLONEDDS_URI=file://${SAYCAN_SOURCE_ROOT}/service/dds/loopback.xml")
