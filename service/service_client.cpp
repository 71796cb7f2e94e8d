#include "service/service_client.hpp"

#include "service/dds/publication.hpp"
#include "service/security_documents.hpp"
#include "service/terminal_text.hpp"
#include "service/wire.hpp"

#include <algorithm>
#include <stdexcept>

namespace saycan::service {

namespace {

// The writer when this identity's permissions allow it; without an identity, always.
template <class Sample>
std::optional<dds::Writer<Sample>> permitted_writer(bool secured, const dds::Entity& parent,
                                                    const dds::Topic<Sample>& topic) {
  if (!secured) return dds::Writer<Sample>(parent, topic, command_qos());
  try {
    return dds::Writer<Sample>(parent, topic, command_qos());
  } catch (const dds::DdsError&) {
    return std::nullopt;
  }
}

}  // namespace

ServiceClient::ServiceClient(dds_domainid_t domain, const std::optional<SecurityIdentity>& security)
    : participant_(domain, participant_qos(security)),
      secured_(dds::is_secured(participant_)),
      topics_(participant_),
      subscriber_(participant_, secured_ ? dds::Qos().partitions({"*"}) : dds::Qos()),
      cancel_any_publisher_(participant_, dds::Qos().partitions({kCancelAnyPartition})),
      instruction_writer_(permitted_writer(secured_, participant_, topics_.instruction)),
      cancel_writer_(secured_ ? permitted_writer(true, cancel_any_publisher_, topics_.cancel) : std::nullopt),
      status_reader_(subscriber_, topics_.status, state_qos(kStatusReaderDepth)),
      score_table_reader_(subscriber_, topics_.score_table, state_qos(kScoreTableDepth)),
      skills_reader_(subscriber_, topics_.skills, state_qos(1)),
      world_reader_(subscriber_, topics_.world, state_qos(1)),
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
  if (!cancel_writer_) cancel_writer_ = permitted_writer(secured_, participant_, topics_.cancel);
}

const dds::Writer<saycan_msg_dds__Instruction_>& ServiceClient::instruction_writer() const {
  if (!instruction_writer_)
    throw std::runtime_error("this identity's permissions do not allow sending instructions (writing " +
                             topics_.instruction.name() + ")");
  return *instruction_writer_;
}

void ServiceClient::send(const Instruction& instruction) const { write(instruction_writer(), instruction); }

void ServiceClient::cancel(const CancelRequest& cancel) const {
  if (!cancel_writer_)
    throw std::runtime_error("this identity's permissions do not allow canceling (writing " + topics_.cancel.name() +
                             ")");
  write(*cancel_writer_, cancel);
}

void ServiceClient::reload(const ReloadRequest& reload) {
  const auto refused = [&](const std::string& why) {
    return std::runtime_error(std::string("this identity's permissions do not allow reloading (writing ") +
                              kReloadTopic + "): " + why);
  };
  if (!reload_writer_) {
    try {
      if (!reload_topic_) reload_topic_.emplace(reload_topic(participant_));
    } catch (const dds::DdsError& e) {
      throw refused(e.what());
    }
    reload_writer_ = permitted_writer(secured_, participant_, *reload_topic_);
    if (!reload_writer_) throw refused("only an operator's do");
  }
  write(*reload_writer_, reload);
}

int ServiceClient::services_matched() const { return instruction_writer().matched_readers(); }

bool ServiceClient::from_robot(dds_entity_t reader, const dds_sample_info_t& info, const char* robot_id) {
  if (!secured_) return true;
  auto it = partitions_.find(info.publication_handle);
  if (it == partitions_.end()) {
    const auto publication = dds::matched_publication(reader, info.publication_handle);
    if (!publication) return false;  // gone: whether it could speak for the robot is unknown
    it = partitions_.emplace(info.publication_handle, publication->partitions).first;
  }
  const auto own = robot_partition(robot_id != nullptr ? robot_id : "");
  return it->second.size() == 1 && it->second.front() == own;
}

bool ServiceClient::poll(Clock::time_point deadline, const Handlers& handlers) {
  const auto left = std::max(Clock::duration::zero(), deadline - Clock::now());
  waitset_.wait(left);
  std::size_t got = 0;
  got += status_reader_.take_with_info([&](const saycan_msg_dds__Status_& s, const dds_sample_info_t& info) {
    if (!from_robot(status_reader_.handle(), info, s.robot_id)) return;
    auto status = from_sample(s);
    if (!status || !handlers.status) return;
    escape_for_terminal(*status);
    handlers.status(*status);
  });
  got += score_table_reader_.take_with_info([&](const saycan_msg_dds__ScoreTable_& s, const dds_sample_info_t& info) {
    if (!handlers.score_table || !from_robot(score_table_reader_.handle(), info, s.robot_id)) return;
    auto table = from_sample(s);
    escape_for_terminal(table);
    handlers.score_table(table);
  });
  got += skills_reader_.take_with_info(
      [&](const saycan_msg_dds__Skills_& s, const dds_sample_info_t& info) {
        if (!from_robot(skills_reader_.handle(), info, s.robot_id)) return;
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
  got += world_reader_.take_with_info([&](const saycan_msg_dds__World_& s, const dds_sample_info_t& info) {
    if (!handlers.world || !from_robot(world_reader_.handle(), info, s.robot_id)) return;
    auto world = from_sample(s);
    escape_for_terminal(world);
    handlers.world(world);
  });
  return got > 0;
}

bool ServiceClient::poll_until(const std::function<bool()>& done, Clock::time_point deadline,
                               const Handlers& handlers) {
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
