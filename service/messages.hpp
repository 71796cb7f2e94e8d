// What travels on the service's topics, as C++ values. service/wire.hpp converts them to and
// from the C types idlc generates from idl/saycan.idl; nothing else touches those.
#pragma once

#include "planner/run_result.hpp"
#include "sim/robot_state.hpp"
#include "sim/symbolic_state.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::service {

// ACCEPTED (queued), RUNNING, then exactly one of the final four.
enum class RequestState { accepted, running, succeeded, failed, rejected, canceled };

// "ACCEPTED", "RUNNING", "SUCCEEDED", "FAILED", "REJECTED", "CANCELED": the names on the wire.
std::string state_name(RequestState state);
std::optional<RequestState> parse_state(std::string_view name);
bool is_final(RequestState state);

// A request id keys its status: 1 to 64 printable ASCII characters.
inline constexpr std::size_t kMaxRequestIdBytes = 64;

struct Instruction {
  std::string request_id;
  std::string robot_id;
  std::string text;
  std::string mode;    // "" for the default
  int step_limit = 0;  // 0 for the service's default
};

struct CancelRequest {
  std::string request_id;
  std::string robot_id;
};

// Asks the robot's service to read its skills again; answered with a Status of its request id.
struct ReloadRequest {
  std::string request_id;
  std::string robot_id;
};

struct Status {
  std::string request_id;
  std::string robot_id;
  RequestState state = RequestState::accepted;
  int step = 0;  // steps executed so far
  std::string message;
  std::string instruction;
};

// A secured service answers a cancel it refuses with the request's status as it stands and a
// message starting so, then why.
inline constexpr std::string_view kCancelRefused = "cancel refused: ";
inline bool is_cancel_refusal(const Status& status) { return status.message.starts_with(kCancelRefused); }

struct ScoreTable {
  std::string request_id;
  std::string robot_id;
  planner::Mode mode = planner::Mode::saycan;
  planner::StepRecord step;  // its base pose is not on the wire (World carries the robot's)
};

struct SkillInfo {
  std::string text;
  std::string family;
  std::string origin;
};

struct SkillList {
  std::string robot_id;
  std::vector<SkillInfo> skills;
};

struct World {
  std::string robot_id;
  sim::SymbolicState state;
  sim::BasePose base;
};

// The service that serves a robot id, as it announces itself before serving.
struct Owner {
  std::string robot_id;
  std::string host;
  int pid = 0;
  long long started_ns = 0;
};

// "SUCCEEDED: done after 5 steps", "REJECTED: the instruction is empty": for a person.
std::string status_text(const Status& status);

}  // namespace saycan::service
