// The options every command that talks DDS takes: which domain, which robot's service, how
// long to wait for it, and the DDS Security identity to join with.
#pragma once

#include "cli/cli.hpp"
#include "service/security_identity.hpp"

#include <dds/dds.h>

#include <chrono>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

namespace saycan::cli {

inline constexpr const char* kSecurityHelp =
    "  --security DIR/NAME   join with the DDS Security identity NAME of DIR (saycan security add)\n";

inline const std::set<std::string> kDomainOptions = {"domain", "robot", "timeout", "security"};
inline const std::string kDomainOptionsHelp = std::string(
    "  --domain N    DDS domain id, 0 to 232 (default: CYCLONEDDS_URI's, else 0)\n"
    "  --robot ID    the robot whose service to talk to (default robot)\n"
    "  --timeout S   seconds to wait for a service (default 10)\n") + kSecurityHelp;

inline constexpr const char* kDefaultRobotId = "robot";

// For the commands that show the local view by default (skills, world), where --robot names
// the robot profile: --service asks the running services instead (--domain implies it).
inline const std::set<std::string> kServiceQueryOptions = {"domain", "robot-id", "timeout", "security"};
inline const std::string kServiceQueryHelp = std::string(
    "  --service       ask the services running on the DDS domain instead (every robot's, or --robot-id's)\n"
    "  --domain N      DDS domain id, 0 to 232 (implies --service)\n"
    "  --robot-id ID   only the service of this robot\n"
    "  --timeout S     seconds to wait for a service (default 10)\n") + kSecurityHelp;
inline bool asks_service(const Args& args) { return args.flag("service") || args.value("domain").has_value(); }

inline dds_domainid_t domain_of(const Args& args) {
  return args.value("domain") ? static_cast<dds_domainid_t>(args.integer_or("domain", 0, 0, 232)) : DDS_DOMAIN_DEFAULT;
}

// --security DIR/NAME, if given; a malformed one is a usage error.
inline std::optional<service::SecurityIdentity> security_of(const Args& args) {
  const auto given = args.value("security");
  if (!given) return std::nullopt;
  try {
    return service::SecurityIdentity::parse(*given);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

inline std::chrono::milliseconds timeout_of(const Args& args) {
  return std::chrono::milliseconds(static_cast<long long>(args.number_or("timeout", 10.0, 0.1, 86400.0) * 1000.0));
}

}  // namespace saycan::cli
