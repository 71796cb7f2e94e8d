// The service under load: client threads, each with its own DDS participant, send
// instructions one after another to one service and follow each to its final status, while
// an observer counts every final status of every request on the domain. A request is lost
// when no final status arrives for it, duplicated when more than one does.
#pragma once

#include "service/security_identity.hpp"

#include <dds/dds.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace saycan::service {

struct ServiceBenchmarkOptions {
  int clients = 8;
  int requests_per_client = 25;
  int step_limit = 2;  // short runs: the figures are the service's, not the planner's
  std::chrono::milliseconds timeout{10000};
  // The identity the clients and the observer join with (one operator's); none: unsecured.
  std::optional<SecurityIdentity> security;
};

struct ServiceBenchmarkResult {
  int requests = 0;
  int lost = 0;
  int duplicated = 0;
  int succeeded = 0, failed = 0, rejected = 0, canceled = 0;
  std::vector<double> accepted_ms;  // send to ACCEPTED, per request answered
  std::vector<double> final_ms;     // send to the final status
  double wall_s = 0.0;
};

ServiceBenchmarkResult run_service_benchmark(dds_domainid_t domain, const std::string& robot_id,
                                             const ServiceBenchmarkOptions& options);

}  // namespace saycan::service
