#include "service/send_instruction.hpp"

#include <algorithm>
#include <cstdio>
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

  while (!client.has_service(instruction.robot_id) || client.services_matched() == 0) {
    if (Clock::now() >= deadline) {
      result.end = SendResult::End::no_service;
      result.problem = "no service for robot '" + instruction.robot_id + "' found within " + seconds_text(timeout);
      return result;
    }
    client.poll(std::min(deadline, Clock::now() + 50ms), handlers);
  }

  client.send(instruction);
  result.sent = Clock::now();
  auto sent = result.sent;
  bool cancel_sent = false;
  while (!result.final) {
    if (cancel != nullptr && *cancel && answered && !cancel_sent) {
      client.cancel({instruction.request_id, instruction.robot_id});
      cancel_sent = true;
    }
    if (gone) {
      result.end = SendResult::End::service_gone;
      result.problem = "the service of robot '" + instruction.robot_id + "' went away before the request ended";
      break;
    }
    if (!answered) {
      if (Clock::now() >= deadline) {
        result.end = SendResult::End::no_answer;
        result.problem =
            "the service of robot '" + instruction.robot_id + "' did not answer within " + seconds_text(timeout);
        break;
      }
      if (Clock::now() - sent >= kResendEvery) {
        client.send(instruction);
        sent = Clock::now();
      }
    }
    client.poll(answered ? Clock::now() + 100ms : std::min(deadline, sent + kResendEvery), handlers);
  }
  if (result.final) {
    const auto grace = Clock::now() + kTablesGrace;
    while (static_cast<int>(tables.size()) < result.final->step && Clock::now() < grace) client.poll(grace, handlers);
  }
  for (auto& [index, table] : tables) result.tables.push_back(std::move(table));
  return result;
}

}  // namespace saycan::service
