// A program's connection to the saycan services of one DDS domain: it sends instructions,
// cancels and reloads, and hands over what the services publish (statuses, score tables, skills, worlds)
// as it arrives, late-joiner history included. Every text it hands over has its control
// characters escaped (service/terminal_text.hpp): whoever prints it prints no raw ones.
//
// With a DDS Security identity (its own, or CYCLONEDDS_URI's) it reads every robot's partition and drops any state
// sample whose writer's partition is not its robot id's, so that a service permitted for one robot id cannot speak for
// another; it has the writers its permissions allow (none for an observer), and writes cancels in the cancel-any
// partition when they allow that.
#pragma once

#include "service/dds/participant.hpp"
#include "service/dds/publisher.hpp"
#include "service/dds/read_condition.hpp"
#include "service/dds/reader.hpp"
#include "service/dds/security_state.hpp"
#include "service/dds/subscriber.hpp"
#include "service/dds/waitset.hpp"
#include "service/dds/writer.hpp"
#include "service/messages.hpp"
#include "service/security_identity.hpp"
#include "service/topics.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace saycan::service {

class ServiceClient {
 public:
  using Clock = std::chrono::steady_clock;

  // What to do with each kind of sample; an empty handler drops them.
  struct Handlers {
    std::function<void(const Status&)> status;
    std::function<void(const ScoreTable&)> score_table;
    std::function<void(const SkillList&)> skills;
    std::function<void(const World&)> world;
    // A robot's service went away (its skills lost their writer).
    std::function<void(const std::string& robot_id)> service_gone;
  };

  explicit ServiceClient(dds_domainid_t domain, const std::optional<SecurityIdentity>& security = std::nullopt);

  // These four throw std::runtime_error when this identity's permissions allow no such writer.
  void send(const Instruction& instruction) const;
  void cancel(const CancelRequest& cancel) const;
  // Its writer is made on the first reload, as few clients ever send one.
  void reload(const ReloadRequest& reload);
  // How many services' instruction readers this client's writer is matched with.
  int services_matched() const;
  // The robots whose services this client has heard of (their skills) and not seen go.
  const std::set<std::string>& services() const { return services_; }
  bool has_service(const std::string& robot_id) const { return services_.count(robot_id) != 0; }

  // Blocks until something arrives or `deadline` passes, then hands everything there is to
  // the handlers. Returns whether anything arrived.
  bool poll(Clock::time_point deadline, const Handlers& handlers);
  // Polls until `done()` holds (true) or `deadline` passes (false).
  bool poll_until(const std::function<bool()>& done, Clock::time_point deadline, const Handlers& handlers);
  // Polls until nothing arrived for `quiet`, or `deadline` passes: what late joiners are handed
  // comes in a burst once a service is matched, with no end marked.
  void poll_quiet(Clock::duration quiet, Clock::time_point deadline, const Handlers& handlers);

 private:
  const dds::Writer<saycan_msg_dds__Instruction_>& instruction_writer() const;
  // Whether the writer of a sample about `robot_id` may speak for it.
  bool from_robot(dds_entity_t reader, const dds_sample_info_t& info, const char* robot_id);

  dds::Participant participant_;
  bool secured_;
  Topics topics_;
  dds::Subscriber subscriber_;
  dds::Publisher cancel_any_publisher_;
  std::optional<dds::Writer<saycan_msg_dds__Instruction_>> instruction_writer_;
  std::optional<dds::Writer<saycan_msg_dds__Cancel_>> cancel_writer_;
  std::optional<dds::Topic<saycan_msg_dds__Reload_>> reload_topic_;
  std::optional<dds::Writer<saycan_msg_dds__Reload_>> reload_writer_;
  dds::Reader<saycan_msg_dds__Status_> status_reader_;
  dds::Reader<saycan_msg_dds__ScoreTable_> score_table_reader_;
  dds::Reader<saycan_msg_dds__Skills_> skills_reader_;
  dds::Reader<saycan_msg_dds__World_> world_reader_;
  dds::ReadCondition status_ready_, score_table_ready_, skills_ready_, world_ready_;
  dds::WaitSet waitset_;
  std::set<std::string> services_;
  // The partitions of each writer heard from, by publication handle.
  std::unordered_map<dds_instance_handle_t, std::vector<std::string>> partitions_;
};

}  // namespace saycan::service
