#include "service/send_instruction.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>

namespace saycan::service {
namespace {

using namespace std::chrono_literals;
using Clock = ServiceClient::Clock;

// After the final status, how long the score tables it counts may still take to arrive: they
// travel on their own topic.
constexpr auto kTablesGrace = 1s;

std::string seconds_text(std::chrono::milliseconds t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", static_cast<double>(t.count()) / 1000.0);
  return text;
}

// Waits until the robot's service is known and `matched()`; false, with the problem in
// `result`, when the deadline passes first.
bool found_service(ServiceClient& client, const std::string& robot, Clock::time_point deadline,
                   std::chrono::milliseconds timeout, const ServiceClient::Handlers& handlers,
                   const std::function<bool()>& matched, SendResult& result) {
  while (!client.has_service(robot) || !matched()) {
    if (Clock::now() >= deadline) {
      result.end = SendResult::End::no_service;
      result.problem = "no service for robot '" + robot + "' found within " + seconds_text(timeout);
      return false;
    }
    client.poll(std::min(deadline, Clock::now() + 50ms), handlers);
  }
  return true;
}

// Sends with `send`, then again every kResendEvery until `answered`, and follows the request
// until `result.final`, unless the service goes away (`gone`) or does not answer by the
// deadline. `each_turn` runs before every wait.
void follow(ServiceClient& client, const std::string& robot, Clock::time_point deadline,
            std::chrono::milliseconds timeout, const ServiceClient::Handlers& handlers,
            const std::function<void()>& send, const bool& answered, const bool& gone, SendResult& result,
            const std::function<void()>& each_turn = {}) {
  send();
  result.sent = Clock::now();
  auto sent = result.sent;
  while (!result.final) {
    if (each_turn) each_turn();
    if (gone) {
      result.end = SendResult::End::service_gone;
      result.problem = "the service of robot '" + robot + "' went away before the request ended";
      return;
    }
    if (!answered) {
      if (Clock::now() >= deadline) {
        result.end = SendResult::End::no_answer;
        result.problem = "the service of robot '" + robot + "' did not answer within " + seconds_text(timeout);
        return;
      }
      if (Clock::now() - sent >= kResendEvery) {
        send();
        sent = Clock::now();
      }
    }
    client.poll(answered ? Clock::now() + 100ms : std::min(deadline, sent + kResendEvery), handlers);
  }
}

}  // namespace

SendResult send_instruction(ServiceClient& client, const Instruction& instruction, std::chrono::milliseconds timeout,
                            const SendWatch& watch, const std::atomic<bool>* cancel) {
  SendResult result;
  const auto deadline = Clock::now() + timeout;
  bool answered = false, gone = false;
  std::map<int, ScoreTable> tables;
  ServiceClient::Handlers handlers;
  handlers.status = [&](const Status& s) {
    if (s.request_id != instruction.request_id || s.robot_id != instruction.robot_id || result.final) return;
    if (!answered && s.state != RequestState::rejected && watch.accepted) watch.accepted(s);
    answered = true;
    if (is_final(s.state)) result.final = s;
  };
  handlers.score_table = [&](const ScoreTable& t) {
    if (t.request_id != instruction.request_id || t.robot_id != instruction.robot_id) return;
    if (tables.emplace(t.step.index, t).second && watch.table) watch.table(t);
  };
  handlers.service_gone = [&](const std::string& robot) { gone = gone || robot == instruction.robot_id; };

  if (!found_service(
          client, instruction.robot_id, deadline, timeout, handlers, [&] { return client.services_matched() > 0; },
          result)) {
    return result;
  }
  bool cancel_sent = false;
  follow(
      client, instruction.robot_id, deadline, timeout, handlers, [&] { client.send(instruction); }, answered, gone,
      result,
      [&] {
        if (cancel != nullptr && *cancel && answered && !cancel_sent) {
          client.cancel({instruction.request_id, instruction.robot_id});
          cancel_sent = true;
        }
      });
  if (result.final) {
    const auto grace = Clock::now() + kTablesGrace;
    while (static_cast<int>(tables.size()) < result.final->step && Clock::now() < grace) client.poll(grace, handlers);
  }
  for (auto& [index, table] : tables) result.tables.push_back(std::move(table));
  return result;
}

SendResult send_reload(ServiceClient& client, const ReloadRequest& reload, std::chrono::milliseconds timeout) {
  SendResult result;
  const auto deadline = Clock::now() + timeout;
  bool answered = false, gone = false;
  ServiceClient::Handlers handlers;
  handlers.status = [&](const Status& s) {
    if (s.request_id != reload.request_id || s.robot_id != reload.robot_id || result.final) return;
    answered = true;
    if (is_final(s.state)) result.final = s;
  };
  handlers.service_gone = [&](const std::string& robot) { gone = gone || robot == reload.robot_id; };
  // Its writer matches the service only after the first send: the resends cover that.
  if (found_service(
          client, reload.robot_id, deadline, timeout, handlers, [] { return true; }, result)) {
    follow(
        client, reload.robot_id, deadline, timeout, handlers, [&] { client.reload(reload); }, answered, gone, result);
  }
  return result;
}

}  // namespace saycan::service
