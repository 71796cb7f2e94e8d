# llama_peer: llama.cpp's C API alone, the reference that `saycan bench lm` and the peer tests
# hold our engine against. Built only when SAYCAN_PEER_DIR names a folder that
# scripts/peer-llama made (llama.cpp/ with the headers, build/bin/ with the shared libraries).
set(PEER_INCLUDE_DIRS "${SAYCAN_PEER_DIR}/llama.cpp/include" "${SAYCAN_PEER_DIR}/llama.cpp/ggml/include")
find_library(PEER_LLAMA_LIBRARY llama PATHS "${SAYCAN_PEER_DIR}/build/bin" NO_DEFAULT_PATH)
if(NOT PEER_LLAMA_LIBRARY OR NOT EXISTS "${SAYCAN_PEER_DIR}/llama.cpp/include/llama.h")
  message(FATAL_ERROR "SAYCAN_PEER_DIR=${SAYCAN_PEER_DIR} holds no llama.cpp build "
                      "(llama.cpp/include/llama.h and build/bin/libllama.so); run scripts/peer-llama")
endif()

add_executable(llama_peer llama_peer.cpp)
target_include_directories(llama_peer PRIVATE ${PEER_INCLUDE_DIRS} ${SAYCAN_SOURCE_ROOT})
target_link_libraries(llama_peer PRIVATE ${PEER_LLAMA_LIBRARY} nlohmann_json::nlohmann_json)
# The libraries stay in the cache folder; beside the saycan executable is where
# `saycan bench lm` looks for the program.
set_target_properties(llama_peer PROPERTIES
  BUILD_RPATH "${SAYCAN_PEER_DIR}/build/bin"
  RUNTIME_OUTPUT_DIRECTORY "$<TARGET_FILE_DIR:saycan>")
