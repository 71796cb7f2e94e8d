# saycan_service: the DDS service and its clients, over a small RAII layer on the Cyclone DDS C
# API (dds/). The only part that knows DDS; the commands that use it are in cli/.
add_library(saycan_service
  topics.cpp
  messages.cpp
  wire.cpp
  ros2_mirror.cpp
  message_json.cpp
  terminal_text.cpp
  request_id.cpp
  instruction_admission.cpp
  service_client.cpp
  send_instruction.cpp
  request_queue.cpp
  host_name.cpp
  log_directory_lock.cpp
  remembered_requests.cpp
  run_log.cpp
  robot_claim.cpp
  planning_service.cpp
  serve_process.cpp
  service_benchmark.cpp
  service_soak.cpp
  openssl_handles.cpp
  security_documents.cpp
  security_authority.cpp
  security_identity.cpp
)
target_include_directories(saycan_service PUBLIC ${SAYCAN_SOURCE_ROOT})
target_link_libraries(saycan_service PUBLIC saycan_idl saycan_planner PRIVATE OpenSSL::Crypto)

# libFuzzer targets for what comes from clients and the run log (scripts/fuzz; seeds in fuzz/corpus/).
if(SAYCAN_BUILD_FUZZERS)
  saycan_add_fuzzer(runlog_fuzzer SOURCES fuzz/runlog_fuzzer.cpp LIBRARIES saycan_service)
  saycan_add_fuzzer(instruction_fuzzer SOURCES fuzz/instruction_fuzzer.cpp LIBRARIES saycan_service)
endif()
