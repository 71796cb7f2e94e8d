// libFuzzer entry for an instruction as it comes off the wire: the input is its fields,
// request id, robot id, text and mode, each ended by a NUL, then the step limit's four bytes.
// Every field a client controls goes through what the service does with it before the
// planner: the admission checks (refused only with std::invalid_argument), the status echoed
// back and printed by the clients, and the run log's line, written and read back.
#include "service/instruction_admission.hpp"
#include "service/message_json.hpp"
#include "service/run_log.hpp"
#include "service/terminal_text.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace {

std::string next_field(std::string_view& input) {
  const auto end = input.find('\0');
  std::string field(input.substr(0, end));
  input.remove_prefix(end == std::string_view::npos ? input.size() : end + 1);
  return field;
}

saycan::service::RunLog& run_log() {
  static const auto dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("saycan_fuzz_wire_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    return d;
  }();
  // Small, so that rotation and the reading of rotated logs run too.
  static saycan::service::RunLog log(dir, "fuzz", 1 << 16, 64);
  return log;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saycan::service;
  std::string_view input(reinterpret_cast<const char*>(data), size);
  Instruction in;
  in.request_id = next_field(input);
  in.robot_id = next_field(input);
  in.text = next_field(input);
  in.mode = next_field(input);
  if (input.size() >= sizeof(in.step_limit)) std::memcpy(&in.step_limit, input.data(), sizeof(in.step_limit));

  Status status{in.request_id, in.robot_id, RequestState::rejected, 0, "", echoed_text(in.text)};
  status.message = request_id_problem(in.request_id);
  if (status.message.empty()) {
    try {
      const Request request = admitted_request(in, saycan::planner::Mode::saycan, 16);
      status.state = RequestState::accepted;
      status.instruction = request.text;
    } catch (const std::invalid_argument& e) {
      status.message = e.what();
    }
  }
  (void)terminal_text(dumped(to_json(status)));
  (void)terminal_text(in.text);
  run_log().request(in);
  run_log().status(status);
  return 0;
}
