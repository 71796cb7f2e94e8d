// The dashboard's HTTP side: the page, the report of a past request, and the API
//   GET  /api/robots                         every robot's state
//   GET  /api/events                         Server-Sent Events: robot, table, world, gone
//   POST /api/robots/{robot}/instructions    {"text": ...} -> 202 {"request_id": ...}
//   POST /api/requests/{id}/cancel           -> 202
// Writes need "Authorization: Bearer TOKEN" (401 otherwise). Every refusal is a 4xx with
// {"error": "..."} saying why; bodies and the number of event streams are bounded.
#pragma once

#include "dashboard/event_stream.hpp"
#include "dashboard/fleet_link.hpp"
#include "dashboard/listen_address.hpp"

#include <memory>
#include <string>

namespace httplib {
class Server;
}

namespace saycan::dashboard {

inline constexpr std::size_t kMaxBodyBytes = 16 * 1024;
inline constexpr std::size_t kMaxEventClients = 16;
inline constexpr std::size_t kMaxQueuedEventBytes = 4 << 20;  // per client, before it is dropped

class DashboardServer {
 public:
  DashboardServer(FleetLink& fleet, EventStream& events, std::string token);
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  // Binds the address; returns the port (the one chosen, for port 0). Throws
  // std::runtime_error when it cannot. On a loopback address only requests naming a loopback
  // host are answered, so that a web page elsewhere cannot reach it through DNS rebinding.
  int bind(const ListenAddress& address);
  // Serves until stop().
  void serve();
  void stop();

 private:
  void route();

  FleetLink& fleet_;
  EventStream& events_;
  std::string token_;
  bool loopback_only_ = true;
  std::unique_ptr<httplib::Server> server_;
};

}  // namespace saycan::dashboard
