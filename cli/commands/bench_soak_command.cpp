// saycan bench soak: the service under mixed traffic for minutes, killed and restarted as it goes.
#include "cli/cli.hpp"
#include "cli/planner_loading.hpp"
#include "service/service_soak.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>

namespace saycan::cli {
namespace {

int run(const Args& args) {
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  service::SoakOptions options;
  options.saycan = std::filesystem::read_symlink("/proc/self/exe").string();
  options.duration =
      std::chrono::milliseconds(static_cast<long long>(args.number_or("minutes", 2.0, 0.05, 24 * 60.0) * 60000.0));
  options.clients = static_cast<int>(args.integer_or("clients", options.clients, 1, 64));
  options.restart_every = static_cast<int>(args.integer_or("restart-every", options.restart_every, 0, 1000000));
  options.queue = static_cast<int>(args.integer_or("queue", options.queue, 1, 10000));
  options.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 62));
  options.domain = static_cast<dds_domainid_t>(args.integer_or("domain", 0, 0, 232));
  options.timeout =
      std::chrono::milliseconds(static_cast<long long>(args.number_or("timeout", 120.0, 1.0, 3600.0) * 1000.0));
  options.serve_options = serve_child_words(args);
  // The log the restarts recover from: a fresh directory unless one is given.
  const bool own_log = !args.value("log");
  if (own_log) {
    std::string pattern = (std::filesystem::temp_directory_path() / "saycan-soak-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot make a directory for the soak's log in " +
                               std::filesystem::temp_directory_path().string());
    options.log_dir = pattern;
  } else {
    options.log_dir = *args.value("log");
  }

  const auto r = service::run_soak(options);
  if (own_log) std::filesystem::remove_all(options.log_dir);

  int wrong_count = 0;  // requests whose log holds other than one final status
  for (const auto& [n, requests] : r.logged_finals_per_request) wrong_count += n == 1 ? 0 : requests;
  nlohmann::json finals_per_request = nlohmann::json::object();
  for (const auto& [n, requests] : r.logged_finals_per_request) finals_per_request[std::to_string(n)] = requests;
  const double growth = r.rss_end_mb - r.rss_start_mb;
  if (args.flag("json")) {
    std::cout << nlohmann::json{{"minutes", options.duration.count() / 60000.0},
                                {"clients", options.clients},
                                {"restart_every", options.restart_every},
                                {"queue", options.queue},
                                {"requests", r.requests},
                                {"lost", r.lost},
                                {"duplicated", r.duplicated},
                                {"restarts", r.restarts},
                                {"kinds", r.kinds},
                                {"final_states", r.final_states},
                                {"logged_finals_per_request", finals_per_request},
                                {"rss_start_mb", r.rss_start_mb},
                                {"rss_end_mb", r.rss_end_mb},
                                {"rss_max_mb", r.rss_max_mb},
                                {"rss_growth_mb", growth},
                                {"wall_s", r.wall_s},
                                {"problems", r.problems}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << std::fixed << std::setprecision(1) << r.requests << " requests from " << options.clients
              << " clients in " << r.wall_s << " s, the service killed and restarted " << r.restarts
              << " times: " << r.lost << " lost, " << r.duplicated << " duplicated\n  kinds:";
    for (const auto& [k, n] : r.kinds) std::cout << " " << k << " " << n;
    std::cout << "\n  final states:";
    for (const auto& [k, n] : r.final_states) std::cout << " " << k << " " << n;
    std::cout << "\n  final statuses per request in the log:";
    for (const auto& [n, requests] : r.logged_finals_per_request) std::cout << " " << n << ": " << requests;
    std::cout << "\n  service resident memory: " << r.rss_start_mb << " MB (the first service, before its kill), "
              << r.rss_end_mb << " MB (the last killed, before its kill; " << std::showpos << growth << std::noshowpos
              << " MB), at most " << r.rss_max_mb << " MB\n";
    for (const auto& p : r.problems) std::cout << "  " << p << "\n";
  }
  return r.lost == 0 && r.duplicated == 0 && wrong_count == 0 ? 0 : 1;
}

}  // namespace

Command bench_soak_command() {
  return {"bench soak",
          "soak: mixed traffic for minutes, the service killed and restarted, lost and duplicated requests, memory",
          "usage: saycan bench soak [--minutes N] [--clients N] [--restart-every K] [--domain N] [--json]\n"
          "\n"
          "Starts `saycan serve` as a process of its own with a run log and a small queue, then N\n"
          "client threads, each with its own DDS participant, send mixed traffic until the time is up:\n"
          "valid instructions, invalid ones (empty, oversized, invalid UTF-8, an unknown mode, a step\n"
          "limit out of range), cancels, duplicate request ids and bursts past the queue, following\n"
          "each request to its final status and resending until the service answers. Every K requests\n"
          "the service is killed with SIGKILL and started again on the same log. Prints how many\n"
          "requests were lost (no final status heard) or duplicated (more than one final status in\n"
          "the log, or two different final states heard), the final states, how many final statuses\n"
          "the log holds per request, and the service's resident memory: the first service's before\n"
          "its kill, the last killed one's before its kill (each served K requests; a restarted\n"
          "service starts small again, so this shows what later ones keep more of), the most seen.\n"
          "Exits 1 when any request was lost or duplicated or the log holds other than one final\n"
          "status for it.\n",
          join({{
                    {"minutes", "N", "how long clients send (default 2; fractions allowed)"},
                    {"clients", "N", "client threads (default 4)"},
                    {"restart-every", "K", "requests between kills (default 50; 0: never)"},
                    {"queue", "N", "the service's queue (default 4, so that bursts of N+4 go past it)"},
                    {"seed", "N", "the traffic's random seed (default 1)"},
                    {"domain", "N", "DDS domain id (default 0)"},
                    {"timeout", "S", "seconds a request may wait for its final status (default 120)"},
                    {"log", "DIR", "keep the service's log there (default: a temporary directory, removed)"},
                    {"json", "",
                     "{\"requests\", \"lost\", \"duplicated\", \"restarts\", \"kinds\", \"final_states\", "
                     "\"logged_finals_per_request\", \"rss_start_mb\", \"rss_end_mb\", \"rss_growth_mb\", ...}"},
                },
                kServeChildOptions}),
          run};
}

}  // namespace saycan::cli
