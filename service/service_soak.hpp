// The service under mixed traffic for a long time, killed and started again as it goes: the
// soak behind `saycan bench soak`. Client threads, each with its own DDS participant, send
// valid instructions, invalid ones (empty, oversized, invalid UTF-8, an unknown mode, a step
// limit out of range), cancels, duplicate request ids and bursts past the queue, and follow
// each request to its final status, resending until the service answers. Every K requests
// the service is killed with SIGKILL and started again on the same log, as a crash would do.
//
// A request is lost when no final status for it was ever heard; duplicated when the log
// holds more than one final status for it, or two different final states were heard. The
// service's resident memory is taken before each kill and at the end.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace saycan::service {

struct SoakOptions {
  std::string saycan;                      // the binary that runs `saycan serve`
  std::vector<std::string> serve_options;  // passed on (--model, ...)
  dds_domainid_t domain = 0;
  std::chrono::milliseconds duration{120000};
  int clients = 4;
  int restart_every = 50;  // requests; 0: never
  int queue = 4;           // the service's queue, small so that bursts go past it
  std::uint64_t seed = 1;
  std::filesystem::path log_dir;
  // How long a request may go without its final status (restarts included).
  std::chrono::milliseconds timeout{120000};
};

struct SoakResult {
  int requests = 0;
  int lost = 0;
  int duplicated = 0;
  int restarts = 0;
  std::map<std::string, int> kinds;              // "valid", "invalid", "cancel", "duplicate", "burst"
  std::map<std::string, int> final_states;       // the first final state heard, per request
  std::map<int, int> logged_finals_per_request;  // final statuses in the log -> requests with that many
  // The first service's before its kill (after kWarmUp when never killed), the last killed
  // one's before its kill (the one at the end when never killed), the most seen.
  double rss_start_mb = 0.0, rss_end_mb = 0.0, rss_max_mb = 0.0;
  double wall_s = 0.0;
  std::vector<std::string> problems;  // the first lost or duplicated requests, for a person
};

SoakResult run_soak(const SoakOptions& options);

}  // namespace saycan::service
