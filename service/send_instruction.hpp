// Sending one instruction and following it to its end, as `saycan send` and the service
// benchmark do (and a reload, as `saycan reload` does). The instruction is sent once the robot's service is known (its
// skills have arrived) and matched, and sent again, with the same request id, every half second until the service
// answers: the service runs a request id once, so a sample lost to a service that had not yet matched this client costs
// only the wait. Once answered, it waits for the final status however long the run takes, unless the service goes away.
#pragma once

#include "service/messages.hpp"
#include "service/service_client.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace saycan::service {

// How often an instruction not yet answered is sent again.
inline constexpr std::chrono::milliseconds kResendEvery{500};

struct SendResult {
  enum class End { finished, no_service, no_answer, service_gone };
  End end = End::finished;
  std::optional<Status> final;              // when finished
  std::vector<ScoreTable> tables;           // the request's, in step order
  ServiceClient::Clock::time_point sent{};  // when it was first sent
  std::string problem;                      // for a person, when not finished
};

struct SendWatch {
  // Once, at the first status that shows the request taken. The status topic keeps only the
  // last state of a request, so that may be RUNNING, or even its end, rather than ACCEPTED.
  std::function<void(const Status&)> accepted;
  std::function<void(const ScoreTable&)> table;  // every step's table, once each
};

// `timeout`: how long to wait for the service to be found and to answer. Once `cancel` is set
// (by a signal handler, say; it is looked at ten times a second), the request is canceled.
SendResult send_instruction(ServiceClient& client, const Instruction& instruction, std::chrono::milliseconds timeout,
                            const SendWatch& watch = {}, const std::atomic<bool>* cancel = nullptr);

// Asks the robot's service to reload its skills (saycan reload), the same way: sent again until
// answered, then followed to its final status (SUCCEEDED, or FAILED with the skills in use
// kept). Throws std::runtime_error when this identity's permissions do not allow it.
SendResult send_reload(ServiceClient& client, const ReloadRequest& reload, std::chrono::milliseconds timeout);

}  // namespace saycan::service
