#include "cli/service_query.hpp"

#include <stdexcept>

namespace saycan::cli {

using namespace std::chrono_literals;

void await_service(service::ServiceClient& client, const std::function<bool()>& found,
                   const std::optional<std::string>& robot, service::ServiceClient::Clock::time_point deadline,
                   const service::ServiceClient::Handlers& handlers) {
  if (client.poll_until(found, deadline, handlers)) return;
  throw std::runtime_error(robot ? "no service for robot '" + *robot + "' found" : "no service found on the domain");
}

void await_service(service::ServiceClient& client, const std::optional<std::string>& robot,
                   service::ServiceClient::Clock::time_point deadline,
                   const service::ServiceClient::Handlers& handlers) {
  await_service(
      client, [&] { return robot ? client.has_service(*robot) : !client.services().empty(); }, robot, deadline,
      handlers);
}

void settle(service::ServiceClient& client, const service::ServiceClient::Handlers& handlers) {
  client.poll_quiet(300ms, service::ServiceClient::Clock::now() + 2s, handlers);
}

}  // namespace saycan::cli
