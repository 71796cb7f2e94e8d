// saycan bench service: a service under concurrent clients, over real DDS.
#include "bench/statistics.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "cli/planner_loading.hpp"
#include "planner/step_limit.hpp"
#include "service/security_authority.hpp"
#include "service/serve_process.hpp"
#include "service/service_benchmark.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

namespace saycan::cli {
namespace {

// One benchmark: `saycan serve` as a process of its own, as it runs, under a robot id no other
// service on the domain has, with `service_identity` when secured.
nlohmann::json measure(const Args& args, const service::ServiceBenchmarkOptions& options, dds_domainid_t domain,
                       const std::string& robot_id, const std::optional<service::SecurityIdentity>& service_identity) {
  std::vector<std::string> serve_options = {"--domain", std::to_string(domain), "--robot-id", robot_id};
  const auto passed = serve_child_words(args);
  serve_options.insert(serve_options.end(), passed.begin(), passed.end());
  if (service_identity) serve_options.insert(serve_options.end(), {"--security", service_identity->text()});
  service::ServeProcess serve(std::filesystem::read_symlink("/proc/self/exe").string(), serve_options);
  const auto r = service::run_service_benchmark(domain, robot_id, options);
  serve.stop();

  return {{"clients", options.clients},
          {"requests_per_client", options.requests_per_client},
          {"step_limit", options.step_limit},
          {"requests", r.requests},
          {"lost", r.lost},
          {"duplicated", r.duplicated},
          {"succeeded", r.succeeded},
          {"failed", r.failed},
          {"rejected", r.rejected},
          {"canceled", r.canceled},
          {"accepted_median_ms", r.accepted_ms.empty() ? 0.0 : bench::median(r.accepted_ms)},
          {"accepted_p95_ms", r.accepted_ms.empty() ? 0.0 : bench::percentile(r.accepted_ms, 0.95)},
          {"final_median_ms", r.final_ms.empty() ? 0.0 : bench::median(r.final_ms)},
          {"final_p95_ms", r.final_ms.empty() ? 0.0 : bench::percentile(r.final_ms, 0.95)},
          {"requests_per_second", r.requests / r.wall_s},
          {"wall_s", r.wall_s}};
}

void print(const nlohmann::json& out, const char* heading) {
  std::cout << heading << std::fixed << std::setprecision(1) << out["requests"].get<int>() << " requests from "
            << out["clients"].get<int>() << " clients in " << out["wall_s"].get<double>()
            << " s: " << out["lost"].get<int>() << " lost, " << out["duplicated"].get<int>() << " duplicated; "
            << out["succeeded"].get<int>() << " succeeded, " << out["failed"].get<int>() << " failed, "
            << out["rejected"].get<int>() << " rejected, " << out["canceled"].get<int>() << " canceled\n"
            << std::setprecision(2) << "send -> ACCEPTED  median " << out["accepted_median_ms"].get<double>()
            << " ms, p95 " << out["accepted_p95_ms"].get<double>() << " ms\n"
            << "send -> final     median " << out["final_median_ms"].get<double>() << " ms, p95 "
            << out["final_p95_ms"].get<double>() << " ms\n";
}

bool intact(const nlohmann::json& out) { return out["lost"].get<int>() == 0 && out["duplicated"].get<int>() == 0; }

int run(const Args& args) {
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  const FigureFloors floors(args);
  service::ServiceBenchmarkOptions options;
  options.clients = static_cast<int>(args.integer_or("clients", options.clients, 1, 64));
  options.requests_per_client = static_cast<int>(args.integer_or("requests", options.requests_per_client, 1, 100000));
  options.step_limit = static_cast<int>(args.integer_or("step-limit", options.step_limit, 1, planner::kMaxStepLimit));
  options.timeout =
      std::chrono::milliseconds(static_cast<long long>(args.number_or("timeout", 10.0, 0.1, 3600.0) * 1000.0));
  const auto domain = static_cast<dds_domainid_t>(args.integer_or("domain", 0, 0, 232));
  const std::string robot_id = "bench-" + std::to_string(::getpid());

  auto out = measure(args, options, domain, robot_id, std::nullopt);
  bool ok = intact(out);
  if (args.flag("secure")) {
    // The same load again with DDS Security, identities issued for this run alone.
    const struct Scratch {
      std::filesystem::path path;
      ~Scratch() { std::filesystem::remove_all(path); }
    } scratch{std::filesystem::temp_directory_path() / ("saycan-bench-security-" + std::to_string(::getpid()))};
    const auto& dir = scratch.path;
    std::filesystem::remove_all(dir);
    service::init_authority(dir, std::chrono::days(1));
    const auto now = std::chrono::system_clock::now();
    service::add_identity(dir, {"bench-service", service::Role::service, robot_id, false, now - std::chrono::minutes(5),
                                now + std::chrono::days(1)});
    service::add_identity(dir, {"bench-operator", service::Role::operator_, "", false, now - std::chrono::minutes(5),
                                now + std::chrono::days(1)});
    auto secured_options = options;
    secured_options.security = service::SecurityIdentity{dir, "bench-operator"};
    auto secured = measure(args, secured_options, domain, robot_id, service::SecurityIdentity{dir, "bench-service"});
    ok = ok && intact(secured);
    const auto ratio = [&](const char* key) {
      const double unsecured = out[key].get<double>();
      return unsecured > 0.0 ? secured[key].get<double>() / unsecured : 0.0;
    };
    secured["accepted_p95_ratio"] = ratio("accepted_p95_ms");
    secured["final_p95_ratio"] = ratio("final_p95_ms");
    secured["unsecured"] = out;
    out = secured;
  }
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
  } else if (args.flag("secure")) {
    print(out["unsecured"], "unsecured: ");
    print(out, "secured:   ");
    std::cout << "secured / unsecured p95: ACCEPTED " << out["accepted_p95_ratio"].get<double>() << "x, final "
              << out["final_p95_ratio"].get<double>() << "x\n";
  } else {
    print(out, "");
  }
  if (!ok) return 1;
  floors.check(out);
  return 0;
}

}  // namespace

Command bench_service_command() {
  return {"bench service", "service benchmark: concurrent clients over DDS, lost and duplicated requests, latencies",
          "usage: saycan bench service [--clients N] [--requests N] [--step-limit N] [--domain N] [--secure]\n"
          "                           [--json] [--min KEY=VALUE]\n"
          "\n"
          "Starts `saycan serve` as a process of its own on the domain, then N client threads, each\n"
          "with its own DDS participant, send instructions one after another and follow each to its\n"
          "final status, while an observer counts the final statuses of every request. Prints how many\n"
          "requests were lost (no final status) or duplicated (more than one), and the median and 95th\n"
          "percentile of the time from sending to ACCEPTED and to the final status. Exits 1 when any\n"
          "request was lost or duplicated.\n",
          join({{
                    {"clients", "N", "client threads (default 8)"},
                    {"requests", "N", "instructions per client (default 25)"},
                    {"step-limit", "N", "steps per run (default 2: short runs, so the figures are the service's)"},
                    {"domain", "N", "DDS domain id (default 0)"},
                    {"timeout", "S", "seconds a request may go unanswered (default 10)"},
                    {"secure", "",
                     "then the same with DDS Security (a CA and identities made for the run): the secured figures, "
                     "\"unsecured\": the first run's, and \"accepted_p95_ratio\", \"final_p95_ratio\" (secured over "
                     "unsecured); exits 1 when either run lost any"},
                    {"json", "",
                     "{\"requests\", \"lost\", \"duplicated\", \"accepted_median_ms\", \"accepted_p95_ms\", "
                     "\"final_median_ms\", \"final_p95_ms\", \"requests_per_second\", ...}"},
                    min_option("requests_per_second"),
                },
                kServeChildOptions}),
          run};
}

}  // namespace saycan::cli
