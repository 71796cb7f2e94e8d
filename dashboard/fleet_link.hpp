// The dashboard's one connection to the DDS domain: a thread that hands everything the
// services publish to the Fleet and its events to the EventStream, and that writes the
// instructions and cancels the HTTP side asks for. Its participant is a ServiceClient's, made
// as every client makes it: with a DDS Security identity it joins, sends and cancels as that
// identity.
#pragma once

#include "dashboard/event_stream.hpp"
#include "dashboard/fleet.hpp"
#include "dashboard/instruction_body.hpp"
#include "service/service_client.hpp"

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace saycan::dashboard {

class FleetLink {
 public:
  FleetLink(dds_domainid_t domain, const std::optional<service::SecurityIdentity>& security, const sim::Scene& scene,
            EventStream& events);
  ~FleetLink();
  FleetLink(const FleetLink&) = delete;
  FleetLink& operator=(const FleetLink&) = delete;

  nlohmann::json robots() const;
  // A subscription that starts with the whole state; null when there are too many.
  std::shared_ptr<EventStream::Subscription> subscribe();
  std::optional<std::string> report(const std::string& request_id) const;
  // The new request's id; none when no service of that robot is known. Throws
  // std::runtime_error saying why when this identity may not send.
  std::optional<std::string> send(const std::string& robot_id, const InstructionBody& body);
  // False when the request is not one the dashboard knows of.
  bool cancel(const std::string& request_id);

 private:
  struct Outgoing {
    service::Instruction instruction;
    service::ServiceClient::Clock::time_point give_up;
  };
  void run();
  void apply(const Events& events);
  void write_outgoing();

  Fleet fleet_;
  EventStream& events_;
  service::ServiceClient client_;  // its poll() and cancel() on the thread alone; send() under mutex_
  mutable std::mutex mutex_;       // the fleet, the outgoing instructions and cancels
  std::map<std::string, Outgoing> outgoing_;
  std::vector<service::CancelRequest> cancels_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace saycan::dashboard
