#include "service/service_benchmark.hpp"

#include "service/request_id.hpp"
#include "service/send_instruction.hpp"
#include "service/service_client.hpp"

#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>

namespace saycan::service {
namespace {

using namespace std::chrono_literals;
using Clock = ServiceClient::Clock;

constexpr std::array<const char*, 6> kInstructions = {"bring me a snack", "throw away the coke can",
                                                      "bring me a fruit", "put the apple in the drawer",
                                                      "I am thirsty",     "go to the table"};

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

ServiceBenchmarkResult run_service_benchmark(dds_domainid_t domain, const std::string& robot_id,
                                             const ServiceBenchmarkOptions& options) {
  ServiceBenchmarkResult result;
  std::mutex mutex;
  std::vector<std::string> sent;  // every request id the clients sent

  // Every final status on the domain, counted per request, whoever it was meant for.
  std::map<std::string, int> finals;
  std::atomic<bool> clients_done{false};
  ServiceClient observer(domain, options.security);
  ServiceClient::Handlers counting;
  counting.status = [&](const Status& s) {
    if (s.robot_id == robot_id && is_final(s.state)) ++finals[s.request_id];
  };
  if (!observer.poll_until([&] { return observer.has_service(robot_id); }, Clock::now() + options.timeout, counting)) {
    throw std::runtime_error("no service for robot '" + robot_id + "' found");
  }
  std::thread watcher([&] {
    while (!clients_done) observer.poll(Clock::now() + 50ms, counting);
  });

  const auto began = Clock::now();
  std::vector<std::thread> clients;
  for (int c = 0; c < options.clients; ++c) {
    clients.emplace_back([&, c] {
      ServiceClient client(domain, options.security);
      // Each client joins before the clock starts: found the service, and left it the time to
      // match this client in turn (a first sample sent sooner may have to be resent).
      client.poll_until([&] { return client.has_service(robot_id) && client.services_matched() > 0; },
                        Clock::now() + options.timeout, {});
      std::this_thread::sleep_for(250ms);
      for (int i = 0; i < options.requests_per_client; ++i) {
        Instruction instruction{new_request_id(), robot_id,
                                kInstructions[static_cast<std::size_t>(c + i) % kInstructions.size()], "",
                                options.step_limit};
        std::optional<Clock::time_point> accepted;
        SendWatch watch;
        watch.accepted = [&](const Status&) { accepted = Clock::now(); };
        const auto r = send_instruction(client, instruction, options.timeout, watch);
        const auto end = Clock::now();
        std::lock_guard lock(mutex);
        sent.push_back(instruction.request_id);
        if (!r.final) continue;
        if (accepted) result.accepted_ms.push_back(ms_between(r.sent, *accepted));
        result.final_ms.push_back(ms_between(r.sent, end));
        switch (r.final->state) {
          case RequestState::succeeded: ++result.succeeded; break;
          case RequestState::failed: ++result.failed; break;
          case RequestState::rejected: ++result.rejected; break;
          case RequestState::canceled: ++result.canceled; break;
          default: break;
        }
      }
    });
  }
  for (auto& t : clients) t.join();
  result.wall_s = std::chrono::duration<double>(Clock::now() - began).count();
  // Late duplicates would arrive within this.
  std::this_thread::sleep_for(500ms);
  clients_done = true;
  watcher.join();
  observer.poll_quiet(200ms, Clock::now() + 1s, counting);

  result.requests = static_cast<int>(sent.size());
  for (const auto& id : sent) {
    const auto it = finals.find(id);
    if (it == finals.end()) ++result.lost;
    else if (it->second > 1) ++result.duplicated;
  }
  return result;
}

}  // namespace saycan::service
