// The options of the commands that talk DDS: which domain, which robot's service, how long to
// wait for it, and the DDS Security identity to join with.
#pragma once

#include "cli/cli.hpp"
#include "service/security_identity.hpp"

#include <dds/dds.h>

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

namespace saycan::cli {

// What every command that joins a DDS domain as a service or its client takes (serve, send,
// scores, status, cancel, and skills and world with --service).
inline const Options kDdsOptions = {
    {"domain", "N", "DDS domain id, 0 to 232 (default: CYCLONEDDS_URI's, else 0)"},
    {"security", "DIR/NAME", "join with the DDS Security identity NAME of DIR (saycan security add)"},
};

inline constexpr const char* kDefaultRobotId = "robot";
inline const Option kTimeoutOption = {"timeout", "S", "seconds to wait for a service (default 10)"};

// The commands that talk to one robot's service (send, cancel).
inline const Options kServiceClientOptions =
    join({kDdsOptions, {{"robot-id", "ID", "the robot whose service to talk to (default robot)"}, kTimeoutOption}});

// The commands that inspect the services of every robot on the domain, or of one.
inline const Option kRobotIdFilterOption = {"robot-id", "ID",
                                            "only the service of this robot (default: every robot's)"};
inline const Options kServiceInspectOptions = join({kDdsOptions, {kRobotIdFilterOption, kTimeoutOption}});

// For the commands that show the local view by default (skills, world): --service asks the
// running services instead (--domain implies it).
inline const Options kServiceQueryOptions =
    join({{{"service", "", "ask the services running on the DDS domain instead (implied by --domain)"}},
          kServiceInspectOptions});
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
