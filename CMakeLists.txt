cmake_minimum_required(VERSION 3.25)
project(saycan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SAYCAN_BUILD_TESTS "Build the tests" ON)
option(SAYCAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The folder scripts/peer-llama prints: builds the llama.cpp peer program and the peer tests.
set(SAYCAN_PEER_DIR "" CACHE PATH "llama.cpp peer build from scripts/peer-llama (empty: no peer)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra)
if(SAYCAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets, in the fuzz/ folder of each part that reads files (scripts/fuzz builds and
# runs them). Every library is compiled with the fuzzer's coverage instrumentation and
# ASan/UBSan, so that a fuzzer sees the branches of the parser it drives and its faults.
option(SAYCAN_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(SAYCAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SAYCAN_BUILD_FUZZERS needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif()
  # The C++ only: the C of idl/ is the type tables DDS's compiler generates, which no fuzzer
  # drives, and it is built by whichever C compiler is found.
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link,address,undefined;-fno-sanitize-recover=undefined;-fno-omit-frame-pointer>")
  add_link_options(-fsanitize=address,undefined)
endif()
# saycan_add_fuzzer(NAME SOURCES file... LIBRARIES library...)
function(saycan_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 FUZZER "" "" "SOURCES;LIBRARIES")
  add_executable(${name} ${FUZZER_SOURCES})
  target_link_libraries(${name} PRIVATE ${FUZZER_LIBRARIES})
  target_compile_definitions(${name} PRIVATE SAYCAN_FUZZ_MODELS_DIR="${SAYCAN_SOURCE_ROOT}/models")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(ccd REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(OpenSSL 3 REQUIRED)

# Every part includes headers by their folder: "sim/robot_model.hpp".
set(SAYCAN_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")
include(GNUInstallDirs)

add_subdirectory(base)
add_subdirectory(idl)
add_subdirectory(sim)
add_subdirectory(lm)
add_subdirectory(skills)
add_subdirectory(affordance)
add_subdirectory(planner)
add_subdirectory(bench)
add_subdirectory(service)
add_subdirectory(dashboard)
add_subdirectory(cli)
add_subdirectory(examples)
include(cmake/sdk.cmake)

if(SAYCAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
