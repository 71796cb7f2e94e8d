// saycan reload: asks a running service to read its skills again, as SIGHUP does, from wherever
// the domain reaches, and prints what it answered.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "service/request_id.hpp"
#include "service/send_instruction.hpp"

#include <iostream>

namespace saycan::cli {
namespace {

int run(const Args& args) {
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  const service::ReloadRequest reload{service::new_request_id(), args.value_or("robot-id", kDefaultRobotId)};

  service::ServiceClient client(domain_of(args), security_of(args));
  const auto result = service::send_reload(client, reload, timeout_of(args));
  if (!result.final) {
    std::cerr << "saycan reload: " << result.problem << "\n";
    return result.end == service::SendResult::End::service_gone ? 1 : 2;
  }
  const auto& final = *result.final;
  std::cout << "robot " << final.robot_id << ": " << final.message << "\n";
  return final.state == service::RequestState::succeeded ? 0 : 1;
}

}  // namespace

Command reload_command() {
  return {"reload", "ask a robot's service to read its plugins and models again, over DDS",
          "usage: saycan reload [--robot-id ID] [--domain N] [--security DIR/NAME] [--timeout S]\n"
          "\n"
          "Asks the running service of the robot to do what SIGHUP does: read its plugin directory\n"
          "(`saycan serve --plugins DIR`), the affordance model and the learned words again, and plan\n"
          "with them from the next request on, keeping its queue. Prints what the service answered:\n"
          "the new skill count, or why it kept the skills in use (a plugin or manifest that failed to\n"
          "load). Under DDS Security only an operator's identity may ask.\n"
          "\n"
          "Exit status: 0 reloaded, 1 the service kept the skills in use (or went away, or this\n"
          "identity may not ask), 2 a usage error or no service answering within the timeout.\n",
          kServiceClientOptions, run};
}

}  // namespace saycan::cli
