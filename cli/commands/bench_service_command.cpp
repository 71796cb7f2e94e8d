// saycan bench service: a service under concurrent clients, over real DDS.
#include "bench/statistics.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "planner/step_limit.hpp"
#include "service/serve_process.hpp"
#include "service/service_benchmark.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <iostream>

namespace saycan::cli {
namespace {

int run(const std::vector<std::string>& words) {
  const Args args(words, {"json"}, {"clients", "requests", "step-limit", "domain", "model", "affordance", "plugins", "timeout", kMinOption});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  const FigureFloors floors(args);
  service::ServiceBenchmarkOptions options;
  options.clients = static_cast<int>(args.integer_or("clients", options.clients, 1, 64));
  options.requests_per_client = static_cast<int>(args.integer_or("requests", options.requests_per_client, 1, 100000));
  options.step_limit = static_cast<int>(args.integer_or("step-limit", options.step_limit, 1, planner::kMaxStepLimit));
  options.timeout = std::chrono::milliseconds(static_cast<long long>(args.number_or("timeout", 10.0, 0.1, 3600.0) * 1000.0));
  const auto domain = static_cast<dds_domainid_t>(args.integer_or("domain", 0, 0, 232));

  // The service runs as a process of its own, as `saycan serve` does, under a robot id no
  // other service on the domain has.
  const std::string robot_id = "bench-" + std::to_string(::getpid());
  std::vector<std::string> serve_options = {"--domain", std::to_string(domain), "--robot", robot_id};
  for (const char* option : {"model", "affordance", "plugins"}) {
    if (const auto v = args.value(option)) serve_options.insert(serve_options.end(), {std::string("--") + option, *v});
  }
  service::ServeProcess serve(std::filesystem::read_symlink("/proc/self/exe").string(), serve_options);
  const auto r = service::run_service_benchmark(domain, robot_id, options);
  serve.stop();

  const double accepted_median = r.accepted_ms.empty() ? 0.0 : bench::median(r.accepted_ms);
  const double accepted_p95 = r.accepted_ms.empty() ? 0.0 : bench::percentile(r.accepted_ms, 0.95);
  const double final_median = r.final_ms.empty() ? 0.0 : bench::median(r.final_ms);
  const double final_p95 = r.final_ms.empty() ? 0.0 : bench::percentile(r.final_ms, 0.95);
  const nlohmann::json out = {{"clients", options.clients},
                              {"requests_per_client", options.requests_per_client},
                              {"step_limit", options.step_limit},
                              {"requests", r.requests},
                              {"lost", r.lost},
                              {"duplicated", r.duplicated},
                              {"succeeded", r.succeeded},
                              {"failed", r.failed},
                              {"rejected", r.rejected},
                              {"canceled", r.canceled},
                              {"accepted_median_ms", accepted_median},
                              {"accepted_p95_ms", accepted_p95},
                              {"final_median_ms", final_median},
                              {"final_p95_ms", final_p95},
                              {"requests_per_second", r.requests / r.wall_s},
                              {"wall_s", r.wall_s}};
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << std::fixed << std::setprecision(1) << r.requests << " requests from " << options.clients << " clients in " << r.wall_s
              << " s: " << r.lost << " lost, " << r.duplicated << " duplicated; " << r.succeeded << " succeeded, " << r.failed
              << " failed, " << r.rejected << " rejected, " << r.canceled << " canceled\n"
              << std::setprecision(2) << "send -> ACCEPTED  median " << accepted_median << " ms, p95 " << accepted_p95 << " ms\n"
              << "send -> final     median " << final_median << " ms, p95 " << final_p95 << " ms\n";
  }
  if (r.lost != 0 || r.duplicated != 0) return 1;
  floors.check(out);
  return 0;
}

}  // namespace

Command bench_service_command() {
  return {"bench service", "service benchmark: concurrent clients over DDS, lost and duplicated requests, latencies",
          "usage: saycan bench service [--clients N] [--requests N] [--step-limit N] [--domain N] [--json]\n"
          "                           [--min KEY=VALUE]\n"
          "\n"
          "Starts `saycan serve` as a process of its own on the domain, then N client threads, each\n"
          "with its own DDS participant, send instructions one after another and follow each to its\n"
          "final status, while an observer counts the final statuses of every request. Prints how many\n"
          "requests were lost (no final status) or duplicated (more than one), and the median and 95th\n"
          "percentile of the time from sending to ACCEPTED and to the final status. Exits 1 when any\n"
          "request was lost or duplicated.\n"
          "\n"
          "  --clients N      client threads (default 8)\n"
          "  --requests N     instructions per client (default 25)\n"
          "  --step-limit N   steps per run (default 2: short runs, so the figures are the service's)\n"
          "  --domain N       DDS domain id (default 0)\n"
          "  --timeout S      seconds a request may go unanswered (default 10)\n"
          "  --model GGUF, --affordance MODEL, --plugins DIR   passed to saycan serve\n"
          "  --json           {\"requests\", \"lost\", \"duplicated\", \"accepted_median_ms\", \"accepted_p95_ms\",\n"
          "                   \"final_median_ms\", \"final_p95_ms\", \"requests_per_second\", ...}\n" +
              min_option_help(19, "requests_per_second"),
          run};
}

}  // namespace saycan::cli
