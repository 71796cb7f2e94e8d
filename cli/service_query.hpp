// How the inspecting commands (scores, status, skills --service, world --service) meet the
// services on a domain: wait for the first one within --timeout, then read what is still
// arriving, since transient-local samples of the other services and requests come in bursts.
#pragma once

#include "service/service_client.hpp"

#include <functional>
#include <optional>
#include <string>

namespace saycan::cli {

// Polls until `found` holds by `deadline`; otherwise throws, naming the robot looked for.
void await_service(service::ServiceClient& client, const std::function<bool()>& found,
                   const std::optional<std::string>& robot, service::ServiceClient::Clock::time_point deadline,
                   const service::ServiceClient::Handlers& handlers);

// The same, where found means: the service of `robot` is known, or any service without one.
void await_service(service::ServiceClient& client, const std::optional<std::string>& robot,
                   service::ServiceClient::Clock::time_point deadline,
                   const service::ServiceClient::Handlers& handlers);

// Reads on until nothing has arrived for 300 ms, for 2 s at most.
void settle(service::ServiceClient& client, const service::ServiceClient::Handlers& handlers);

}  // namespace saycan::cli
