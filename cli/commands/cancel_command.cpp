// saycan cancel: stops a request, waiting or running, and waits until its service says so.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "service/message_json.hpp"
#include "service/service_client.hpp"

#include <iostream>

namespace saycan::cli {
namespace {

using namespace std::chrono_literals;
using Clock = service::ServiceClient::Clock;

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("give the request id to cancel");
  const std::string id = args.positional().front();
  const auto robot = args.value("robot-id");

  std::optional<service::Status> latest;
  bool gone = false;
  service::ServiceClient::Handlers handlers;
  handlers.status = [&](const service::Status& s) {
    if (s.request_id == id && (!robot || s.robot_id == *robot) && !(latest && is_final(latest->state))) latest = s;
  };
  handlers.service_gone = [&](const std::string& r) { gone = gone || (latest && r == latest->robot_id); };
  service::ServiceClient client(domain_of(args), security_of(args));
  // The request's own status says which robot's service to ask.
  if (!client.poll_until([&] { return latest.has_value(); }, Clock::now() + timeout_of(args), handlers)) {
    throw std::runtime_error("no request " + id + " is known to the services on the domain");
  }
  const bool was_final = is_final(latest->state);
  auto last_sent = Clock::now() - 1s;
  std::optional<Clock::time_point> first_sent;
  while (!is_final(latest->state)) {
    // A status heard after this cancel went out that refuses a cancel refuses this one.
    if (first_sent && service::is_cancel_refusal(*latest)) {
      throw std::runtime_error("the service of robot '" + latest->robot_id + "' refused to cancel " + id + ": " +
                               latest->message.substr(service::kCancelRefused.size()));
    }
    if (gone) throw std::runtime_error("the service of robot '" + latest->robot_id + "' went away");
    // Sent again until answered: a service that had not yet matched this client missed it.
    if (Clock::now() - last_sent >= 500ms) {
      client.cancel({id, latest->robot_id});
      last_sent = Clock::now();
      if (!first_sent) {
        first_sent = last_sent;
        latest->message.clear();  // a refusal from before this cancel is not its answer
      }
    }
    client.poll(Clock::now() + 100ms, handlers);
  }
  if (args.flag("json")) {
    std::cout << service::dumped(service::to_json(*latest)) << "\n";
  } else {
    std::cout << id << " " << service::status_text(*latest) << "\n";
  }
  if (latest->state == service::RequestState::canceled) return 0;
  std::cerr << "saycan cancel: request " << id
            << (was_final ? " had already ended " : " ended before the cancel took: ")
            << service::state_name(latest->state) << "\n";
  return 1;
}

}  // namespace

Command cancel_command() {
  return {
      "cancel", "cancel a request, waiting or running, over DDS",
      "usage: saycan cancel REQUEST_ID [--robot-id ID] [--domain N] [--json]\n"
      "\n"
      "Cancels the request: a waiting one leaves the queue at once, a running one stops after its\n"
      "current step. Waits for its final status and prints it. Exit status 0 when it ended\n"
      "CANCELED, 1 when it had ended otherwise (or did before the cancel took) or the service\n"
      "refused the cancel (a secured service honours one only from the identity that sent the\n"
      "request, or an operator holding cancel-any).\n",
      join({{
                {"json", "",
                 "the final status: {\"request_id\", \"robot_id\", \"state\", \"step\", \"message\", \"instruction\"}"},
            },
            kServiceClientOptions}),
      run};
}

}  // namespace saycan::cli
