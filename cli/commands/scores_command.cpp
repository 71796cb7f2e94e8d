// saycan scores: the score tables a robot's service published, the recent ones or, with
// --follow, each as it comes.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "cli/service_query.hpp"
#include "planner/step_text.hpp"
#include "service/message_json.hpp"
#include "service/service_client.hpp"

#include <iostream>

namespace saycan::cli {
namespace {

using namespace std::chrono_literals;
using Clock = service::ServiceClient::Clock;

int run(const Args& args) {
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  const auto robot = args.value("robot-id");
  const auto request = args.value("request");
  const bool json = args.flag("json"), follow = args.flag("follow");
  const std::size_t top = args.flag("all") ? 0 : kTableRows;

  std::vector<service::ScoreTable> tables;
  std::string last_request;
  const auto print = [&](const service::ScoreTable& t) {
    if (json) {
      std::cout << service::dumped(service::to_json(t), -1) << "\n";
    } else {
      if (t.request_id != last_request) std::cout << "request " << t.request_id << ", robot " << t.robot_id << "\n";
      std::cout << planner::step_text(t.step, t.mode, top) << "\n";
    }
    last_request = t.request_id;
    std::cout << std::flush;
  };
  service::ServiceClient::Handlers handlers;
  handlers.score_table = [&](const service::ScoreTable& t) {
    if ((robot && t.robot_id != *robot) || (request && t.request_id != *request)) return;
    if (follow) print(t);
    else tables.push_back(t);
  };
  service::ServiceClient client(domain_of(args), security_of(args));
  await_service(client, robot, Clock::now() + timeout_of(args), handlers);
  if (follow) {
    for (;;) client.poll(Clock::now() + 1h, handlers);
  }
  settle(client, handlers);
  if (json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& t : tables) list.push_back(service::to_json(t));
    std::cout << service::dumped({{"tables", list}}) << "\n";
  } else {
    for (const auto& t : tables) print(t);
    if (tables.empty()) std::cout << "no score tables yet\n";
  }
  return 0;
}

}  // namespace

Command scores_command() {
  return {"scores", "the score tables a robot's service published over DDS (--follow: as they come)",
          "usage: saycan scores [--follow] [--robot-id ID] [--request ID] [--all] [--domain N] [--json]\n"
          "\n"
          "Prints the score tables the services on the domain still hold (the last 64 steps per robot),\n"
          "each with its step's chosen skill and outcome; with --follow, every new one as it arrives,\n"
          "until interrupted. Without --robot-id, every robot's.\n",
          join({{
                    {"follow", "", "keep printing tables as they arrive"},
                    {"request", "ID", "only this request's tables"},
                    {"all", "", "every row of each table, not the best five"},
                    {"json", "",
                     "{\"tables\": [{\"request_id\", \"robot_id\", \"mode\", \"step\": {\"index\", \"skill\", \"ok\", "
                     "\"reason\", \"scores\", ...}}]}; with --follow one such table object per line"},
                },
                kServiceInspectOptions}),
          run};
}

}  // namespace saycan::cli
