#include "service/service_client.hpp"

#include "service/terminal_text.hpp"
#include "service/wire.hpp"

#include <algorithm>

namespace saycan::service {

ServiceClient::ServiceClient(dds_domainid_t domain)
    : participant_(domain),
      topics_(participant_),
      instruction_writer_(participant_, topics_.instruction, command_qos()),
      cancel_writer_(participant_, topics_.cancel, command_qos()),
      status_reader_(participant_, topics_.status, state_qos(kStatusReaderDepth)),
      score_table_reader_(participant_, topics_.score_table, state_qos(kScoreTableDepth)),
      skills_reader_(participant_, topics_.skills, state_qos(1)),
      world_reader_(participant_, topics_.world, state_qos(1)),
      status_ready_(status_reader_),
      score_table_ready_(score_table_reader_),
      skills_ready_(skills_reader_),
      world_ready_(world_reader_),
      waitset_(participant_) {
  // poll() takes from every reader whichever woke it: the tokens are not needed.
  waitset_.attach(status_ready_, 0);
  waitset_.attach(score_table_ready_, 0);
  waitset_.attach(skills_ready_, 0);
  waitset_.attach(world_ready_, 0);
}

void ServiceClient::send(const Instruction& instruction) const { write(instruction_writer_, instruction); }

void ServiceClient::cancel(const CancelRequest& cancel) const { write(cancel_writer_, cancel); }

int ServiceClient::services_matched() const { return instruction_writer_.matched_readers(); }

bool ServiceClient::poll(Clock::time_point deadline, const Handlers& handlers) {
  const auto left = std::max(Clock::duration::zero(), deadline - Clock::now());
  waitset_.wait(left);
  std::size_t got = 0;
  got += status_reader_.take([&](const saycan_msg_dds__Status_& s) {
    auto status = from_sample(s);
    if (!status || !handlers.status) return;
    escape_for_terminal(*status);
    handlers.status(*status);
  });
  got += score_table_reader_.take([&](const saycan_msg_dds__ScoreTable_& s) {
    if (!handlers.score_table) return;
    auto table = from_sample(s);
    escape_for_terminal(table);
    handlers.score_table(table);
  });
  got += skills_reader_.take(
      [&](const saycan_msg_dds__Skills_& s) {
        auto list = from_sample(s);
        escape_for_terminal(list);
        services_.insert(list.robot_id);
        if (handlers.skills) handlers.skills(list);
      },
      [&](const saycan_msg_dds__Skills_& s) {
        const std::string robot = terminal_text(s.robot_id != nullptr ? s.robot_id : "");
        services_.erase(robot);
        if (handlers.service_gone) handlers.service_gone(robot);
      });
  got += world_reader_.take([&](const saycan_msg_dds__World_& s) {
    if (!handlers.world) return;
    auto world = from_sample(s);
    escape_for_terminal(world);
    handlers.world(world);
  });
  return got > 0;
}

bool ServiceClient::poll_until(const std::function<bool()>& done, Clock::time_point deadline, const Handlers& handlers) {
  while (!done()) {
    if (Clock::now() >= deadline) return false;
    poll(deadline, handlers);
  }
  return true;
}

void ServiceClient::poll_quiet(Clock::duration quiet, Clock::time_point deadline, const Handlers& handlers) {
  while (Clock::now() < deadline && poll(std::min(deadline, Clock::now() + quiet), handlers)) {
  }
}

}  // namespace saycan::service
