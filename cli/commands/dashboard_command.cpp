// saycan dashboard: a web page of every robot on a DDS domain, live, with an HTTP API beside
// it, until SIGINT or SIGTERM.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "cli/world_loading.hpp"
#include "dashboard/access_token.hpp"
#include "dashboard/dashboard_server.hpp"
#include "dashboard/event_stream.hpp"
#include "dashboard/fleet_link.hpp"
#include "dashboard/listen_address.hpp"

#include <pthread.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <iostream>
#include <stdexcept>
#include <thread>

namespace saycan::cli {
namespace {

int run(const Args& args) {
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  dashboard::ListenAddress address;
  try {
    address = dashboard::parse_listen_address(args.value_or("listen", "127.0.0.1:8080"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const auto token_file = args.value("token-file");
  if (!address.loopback() && !token_file) {
    throw UsageError("--listen " + address.host +
                     " reaches beyond this machine: give the writes' token with --token-file FILE");
  }
  const std::string token = token_file ? dashboard::read_access_token(*token_file) : dashboard::new_access_token();
  const auto scene = load_scene(args);
  const auto security = security_of(args);

  // SIGINT and SIGTERM go to this thread alone (sigwait below): blocked before DDS's threads
  // and the server's exist.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  dashboard::EventStream events(dashboard::kMaxEventClients, dashboard::kMaxQueuedEventBytes);
  dashboard::FleetLink fleet(domain_of(args), security, scene, events);
  dashboard::DashboardServer server(fleet, events, token);
  const int port = server.bind(address);
  const std::string host = address.host.find(':') == std::string::npos ? address.host : "[" + address.host + "]";
  const std::string url = "http://" + host + ":" + std::to_string(port) + "/";
  const std::string domain = args.value("domain").value_or("default");
  if (args.flag("json")) {
    nlohmann::json ready = {{"event", "ready"}, {"url", url}, {"port", port}, {"domain", domain}};
    if (!token_file) ready["token"] = token;
    std::cout << ready.dump() << std::endl;
  } else {
    std::cout << "saycan dashboard: " << url << " on DDS domain " << domain << "\n";
    if (token_file) std::cout << "writes need the token of " << *token_file << std::endl;
    else std::cout << "token " << token << " (open " << url << "#token=" << token << ")" << std::endl;
  }
  std::thread serving([&] { server.serve(); });
  int signal = 0;
  sigwait(&signals, &signal);
  server.stop();
  serving.join();
  if (!args.flag("json"))
    std::cout << "saycan dashboard: stopped (" << (signal == SIGINT ? "SIGINT" : "SIGTERM") << ")" << std::endl;
  return 0;
}

}  // namespace

Command dashboard_command() {
  return {"dashboard", "a live web page of every robot on a DDS domain, and an HTTP API to send and cancel",
          "usage: saycan dashboard [--listen HOST:PORT] [--token-file FILE] [--domain N] [--security DIR/NAME] "
          "[--scene FILE] [--json]\n"
          "\n"
          "Serves a page of every robot whose service is on the domain: its state and queue, the current\n"
          "request's steps, its latest score table as bars, the kitchen from above with the robot's path,\n"
          "and its past requests, each opening as the report `saycan run --html` writes. Beside it an API:\n"
          "  GET  /api/robots, GET /api/events (Server-Sent Events: robot, table, world, gone),\n"
          "  POST /api/robots/ROBOT/instructions {\"text\": ...}, POST /api/requests/ID/cancel.\n"
          "Writes need \"Authorization: Bearer TOKEN\": a new token is made and printed at start, unless\n"
          "--token-file gives one. With --security it joins, sends and cancels as that DDS Security\n"
          "identity (an operator's, to send; cancel-any, to cancel others' requests). Runs until SIGINT\n"
          "or SIGTERM.\n",
          join({{
                    {"listen", "HOST:PORT",
                     "where to listen (default 127.0.0.1:8080; port 0: any free one); an address beyond loopback needs "
                     "--token-file"},
                    {"token-file", "FILE", "the writes' token: one line of 16 to 256 printable characters"},
                    kSceneOption,
                    {"json", "", "the ready line as {\"event\": \"ready\", \"url\", \"port\", \"domain\", \"token\"}"},
                },
                kDdsOptions}),
          run};
}

}  // namespace saycan::cli
