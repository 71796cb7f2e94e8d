// The options every command that talks DDS takes: which domain, which robot's service, how
// long to wait for it.
#pragma once

#include "cli/cli.hpp"

#include <dds/dds.h>

#include <chrono>
#include <set>
#include <string>

namespace saycan::cli {

inline const std::set<std::string> kDomainOptions = {"domain", "robot", "timeout"};
inline constexpr const char* kDomainOptionsHelp =
    "  --domain N    DDS domain id, 0 to 232 (default: CYCLONEDDS_URI's, else 0)\n"
    "  --robot ID    the robot whose service to talk to (default robot)\n"
    "  --timeout S   seconds to wait for a service (default 10)\n";

inline constexpr const char* kDefaultRobotId = "robot";

// For the commands that show the local view by default (skills, world), where --robot names
// the robot profile: --service asks the running services instead (--domain implies it).
inline const std::set<std::string> kServiceQueryOptions = {"domain", "robot-id", "timeout"};
inline constexpr const char* kServiceQueryHelp =
    "  --service       ask the services running on the DDS domain instead (every robot's, or --robot-id's)\n"
    "  --domain N      DDS domain id, 0 to 232 (implies --service)\n"
    "  --robot-id ID   only the service of this robot\n"
    "  --timeout S     seconds to wait for a service (default 10)\n";
inline bool asks_service(const Args& args) { return args.flag("service") || args.value("domain").has_value(); }

inline dds_domainid_t domain_of(const Args& args) {
  return args.value("domain") ? static_cast<dds_domainid_t>(args.integer_or("domain", 0, 0, 232)) : DDS_DOMAIN_DEFAULT;
}

inline std::chrono::milliseconds timeout_of(const Args& args) {
  return std::chrono::milliseconds(static_cast<long long>(args.number_or("timeout", 10.0, 0.1, 86400.0) * 1000.0));
}

}  // namespace saycan::cli
