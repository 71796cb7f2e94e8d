// saycan status: where the requests of the services on a DDS domain stand, or one of them.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "cli/service_query.hpp"
#include "cli/text_table.hpp"
#include "service/message_json.hpp"
#include "service/service_client.hpp"

#include <iostream>
#include <map>

namespace saycan::cli {
namespace {

using namespace std::chrono_literals;
using Clock = service::ServiceClient::Clock;

int run(const Args& args) {
  if (args.positional().size() > 1) throw UsageError("give at most one request id");
  const std::optional<std::string> id =
      args.positional().empty() ? std::nullopt : std::optional(args.positional().front());
  const auto robot = args.value("robot-id");
  const bool json = args.flag("json");

  // The latest status of each request, in the order they were first heard of.
  std::vector<std::string> order;
  std::map<std::string, service::Status> latest;
  service::ServiceClient::Handlers handlers;
  handlers.status = [&](const service::Status& s) {
    if ((robot && s.robot_id != *robot) || (id && s.request_id != *id)) return;
    if (!latest.count(s.request_id)) order.push_back(s.request_id);
    latest[s.request_id] = s;
  };
  service::ServiceClient client(domain_of(args), security_of(args));
  const auto deadline = Clock::now() + timeout_of(args);
  await_service(client, robot, deadline, handlers);
  if (id) client.poll_until([&] { return latest.count(*id) != 0; }, std::min(deadline, Clock::now() + 2s), handlers);
  settle(client, handlers);
  if (id && !latest.count(*id)) throw std::runtime_error("no request " + *id + " is known to the services found");

  if (json) {
    if (id) {
      std::cout << service::dumped(service::to_json(latest[*id])) << "\n";
    } else {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& r : order) list.push_back(service::to_json(latest[r]));
      std::cout << service::dumped({{"requests", list}}) << "\n";
    }
    return 0;
  }
  if (id) {
    const auto& s = latest[*id];
    std::cout << s.request_id << "  robot " << s.robot_id << "  step " << s.step << "  \"" << s.instruction << "\"\n"
              << service::status_text(s) << "\n";
    return 0;
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : order) {
    const auto& s = latest[r];
    rows.push_back(
        {s.request_id, s.robot_id, service::state_name(s.state), std::to_string(s.step), s.instruction, s.message});
  }
  std::cout << aligned_columns({"REQUEST", "ROBOT", "STATE", "STEP", "INSTRUCTION", "MESSAGE"}, rows);
  return 0;
}

}  // namespace

Command status_command() {
  return {
      "status", "the requests of the services on a DDS domain, or one request",
      "usage: saycan status [REQUEST_ID] [--robot-id ID] [--domain N] [--json]\n"
      "\n"
      "Lists the latest status of every request the services on the domain still show (the last\n"
      "100 finished per robot, those waiting and running; from before a restart too\n"
      "when the service keeps a log, `saycan serve --log DIR`),\n"
      "or of one request. Without --robot-id, every robot's.\n",
      join({{
                {"json", "",
                 "{\"requests\": [{\"request_id\", \"robot_id\", \"state\", \"step\", \"message\", \"instruction\"}]}, "
                 "or that one object for REQUEST_ID"},
            },
            kServiceInspectOptions}),
      run};
}

}  // namespace saycan::cli
