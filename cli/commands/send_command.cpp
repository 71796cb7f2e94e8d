// saycan send: one instruction to a robot's service over DDS, its score tables as they arrive,
// then how it ended.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "planner/step_limit.hpp"
#include "planner/step_text.hpp"
#include "service/message_json.hpp"
#include "service/request_id.hpp"
#include "service/send_instruction.hpp"

#include <atomic>
#include <csignal>
#include <iostream>

namespace saycan::cli {
namespace {

// Set by the first SIGINT, which then cancels the request instead of ending the program.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void on_interrupt(int) { interrupted = true; }

int exit_code(service::RequestState state) {
  switch (state) {
    case service::RequestState::succeeded: return 0;
    case service::RequestState::rejected: return 2;
    default: return 1;
  }
}

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("give one instruction, quoted, e.g. \"bring me a snack\"");
  const bool json = args.flag("json");
  const std::size_t top = args.flag("all") ? 0 : kTableRows;

  service::Instruction instruction;
  instruction.request_id = service::new_request_id();
  instruction.robot_id = args.value_or("robot-id", kDefaultRobotId);
  instruction.text = args.positional().front();
  instruction.mode = args.value_or("mode", "");
  instruction.step_limit = static_cast<int>(args.integer_or("step-limit", 0, 0, planner::kMaxStepLimit));

  struct sigaction action {};
  action.sa_handler = on_interrupt;
  action.sa_flags = SA_RESETHAND;  // a second Ctrl-C ends the program as usual
  sigaction(SIGINT, &action, nullptr);

  service::ServiceClient client(domain_of(args), security_of(args));
  service::SendWatch watch;
  if (!json) {
    watch.accepted = [](const service::Status& s) {
      std::cout << "request " << s.request_id << " accepted by robot " << s.robot_id << "\n" << std::flush;
    };
    watch.table = [&](const service::ScoreTable& t) {
      std::cout << planner::step_text(t.step, t.mode, top) << "\n" << std::flush;
    };
  }
  const auto result = service::send_instruction(client, instruction, timeout_of(args), watch, &interrupted);
  if (!result.final) {
    std::cerr << "saycan send: " << result.problem << "\n";
    return result.end == service::SendResult::End::service_gone ? 1 : 2;
  }
  const auto& final = *result.final;
  if (json) {
    auto j = service::to_json(final);
    j["steps"] = nlohmann::json::array();
    for (const auto& t : result.tables) j["steps"].push_back(service::to_json(t)["step"]);
    std::cout << service::dumped(j) << "\n";
  } else {
    std::cout << service::status_text(final) << "\n";
  }
  const int code = exit_code(final.state);
  if (code != 0) std::cerr << "saycan send: " << service::status_text(final) << "\n";
  return code;
}

}  // namespace

Command send_command() {
  return {"send", "send an instruction to a robot's service over DDS and follow it to its end",
          "usage: saycan send \"INSTRUCTION\" [--robot-id ID] [--domain N] [--timeout S] [--json]\n"
          "\n"
          "Sends the instruction to the service of robot ID (saycan serve --robot-id ID) and prints each step's\n"
          "score table as it arrives (the best rows, the chosen one marked), then the final status.\n"
          "Ctrl-C cancels the request (a second one quits at once).\n"
          "Exit status: 0 SUCCEEDED, 1 FAILED or CANCELED, 2 REJECTED or no service answering within\n"
          "the timeout.\n",
          join({{
                    {"mode", "M", "saycan, no-affordance or affordance-only (default: the service's)"},
                    {"step-limit", "N", "steps at most, 1 to 100 (default: the service's)"},
                    {"all", "", "print every row of each table, not the best five"},
                    {"json", "",
                     "at the end: {\"request_id\", \"robot_id\", \"state\", \"step\", \"message\", \"instruction\", "
                     "\"steps\": [{\"index\", \"skill\", \"ok\", \"reason\", \"scores\", ...}]}"},
                },
                kServiceClientOptions}),
          run};
}

}  // namespace saycan::cli
