// saycan serve: the planning service of one robot on a DDS domain, until SIGINT or SIGTERM;
// SIGHUP, or `saycan reload` over DDS, reads the plugins, the manifests, the affordance model
// and the learned words again.
#include "cli/cli.hpp"
#include "cli/domain_options.hpp"
#include "cli/planner_loading.hpp"
#include "cli/world_loading.hpp"
#include "service/message_json.hpp"
#include "service/plain_name.hpp"
#include "service/planning_service.hpp"
#include "service/terminal_text.hpp"

#include <nlohmann/json.hpp>

#include <pthread.h>
#include <csignal>
#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace saycan::cli {
namespace {

// The robot id names the run log's file, so it is kept to what any file system takes.
std::string checked_robot_id(const std::string& id) {
  if (!service::is_plain_name(id))
    throw UsageError(std::string("--robot-id expects ") + service::kPlainNameRule + ", got '" + id + "'");
  return id;
}

// The skills of --plugins DIR, the affordance model of `robot` over them and the language
// models with the words learned for them, read now. At the start a plugin or manifest that is skipped is
// reported and the rest served; a reload takes the whole directory or nothing, so there it
// throws, naming the file.
std::shared_ptr<const service::SkillSet> load_skill_set(const Args& args, const sim::Robot& robot,
                                                        const sim::Scene& scene, bool reloading) {
  std::vector<skills::PluginLoadReport::Skipped> skipped;
  auto registry = load_skills(args, scene, skipped);
  if (reloading && !skipped.empty()) throw std::runtime_error(skipped.front().error);
  for (const auto& s : skipped) std::cerr << "saycan serve: skipped " << s.error << "\n";
  auto affordance = load_affordance(args, robot, scene, registry);
  return std::make_shared<const service::SkillSet>(
      service::SkillSet{std::move(registry), std::move(affordance), load_language_models(args)});
}

int run(const Args& args) {
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional().front() + "'");
  const bool json = args.flag("json");

  service::ServiceOptions service_options;
  service_options.robot_id = checked_robot_id(args.value_or("robot-id", kDefaultRobotId));
  service_options.domain = domain_of(args);
  service_options.security = security_of(args);
  service_options.queue_limit =
      static_cast<std::size_t>(args.integer_or("queue", service::kDefaultQueueLimit, 1, 10000));
  service_options.step_pause =
      std::chrono::milliseconds(static_cast<long long>(args.number_or("step-pause", 0.0, 0.0, 3600.0) * 1000.0));
  service_options.planner = planner_options(args);
  if (const auto dir = args.value("log")) service_options.log_dir = *dir;
  service_options.log_max_bytes = static_cast<std::uintmax_t>(
      args.number_or("log-max-mb", static_cast<double>(service::kDefaultLogMaxBytes >> 20), 0.01, 1e6) * (1 << 20));

  // SIGINT, SIGTERM and SIGHUP are taken by this thread alone (sigwait below): blocked before
  // any other thread, DDS's included, exists, so that none of them is interrupted instead.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  auto skill_set = load_skill_set(args, robot, scene, false);
  sim::Kitchen kitchen(robot, scene);

  // A rejected request's id and the notes may carry what a client sent: escaped, as every
  // client prints wire text.
  std::mutex out_mutex;
  service_options.on_final = [&](const service::Status& s) {
    std::lock_guard lock(out_mutex);
    if (json) {
      std::cout << service::dumped({{"event", "final"},
                                    {"request_id", service::terminal_text(s.request_id)},
                                    {"state", service::state_name(s.state)},
                                    {"step", s.step},
                                    {"message", service::terminal_text(s.message)}},
                                   -1)
                << std::endl;
    } else {
      std::cout << service::terminal_text(s.request_id) << " " << service::terminal_text(service::status_text(s))
                << std::endl;
    }
  };
  service_options.on_note = [&](const std::string& note) {
    std::lock_guard lock(out_mutex);
    std::cerr << "saycan serve: " << service::terminal_text(note) << std::endl;
  };
  // Read while the service keeps serving; it changes over between requests.
  service_options.load_skills = [&] { return load_skill_set(args, robot, scene, true); };
  service_options.on_reload = [&](const service::ReloadOutcome& outcome) {
    std::lock_guard lock(out_mutex);
    if (!outcome.reloaded) {
      std::cerr << "saycan serve: " << service::terminal_text(outcome.message) << std::endl;
    } else if (json) {
      std::cout << service::dumped({{"event", "reloaded"}, {"skills", outcome.skills}}, -1) << std::endl;
    } else {
      std::cout << "saycan serve: " << outcome.message << std::endl;
    }
  };

  const std::size_t skill_count = skill_set->registry.size();
  service::PlanningService service(service_options, std::move(skill_set), kitchen);
  const auto log = service.log_path();
  {
    std::lock_guard lock(out_mutex);
    const std::string domain = args.value("domain") ? *args.value("domain") : "default";
    if (json) {
      std::cout << service::dumped({{"event", "ready"},
                                    {"robot_id", service_options.robot_id},
                                    {"domain", domain},
                                    {"skills", skill_count},
                                    {"queue", service_options.queue_limit},
                                    {"log", log ? nlohmann::json(log->string()) : nlohmann::json()}},
                                   -1)
                << std::endl;
    } else {
      std::cout << "saycan serve: robot " << service_options.robot_id << " ready on DDS domain " << domain << ", "
                << skill_count << " skills, queue of " << service_options.queue_limit
                << (log ? ", log " + log->string() : "") << std::endl;
    }
  }

  int signal = 0;
  for (;;) {
    sigwait(&signals, &signal);
    if (signal != SIGHUP) break;
    service.reload();
  }
  service.stop();
  std::lock_guard lock(out_mutex);
  if (!json) std::cout << "saycan serve: stopped (" << (signal == SIGINT ? "SIGINT" : "SIGTERM") << ")" << std::endl;
  return 0;
}

}  // namespace

Command serve_command() {
  return {
      "serve", "run the planning service of one robot on a DDS domain",
      "usage: saycan serve [--robot-id ID] [--domain N] [--log DIR] [OPTIONS]\n"
      "\n"
      "Serves instructions for one robot over DDS (topics rt/saycan/instruction, cancel, status,\n"
      "score_table, skills, world, owner; see idl/saycan.idl) until SIGINT or SIGTERM. Refuses to\n"
      "start when another service answers for the same robot id on the domain. Prints one line\n"
      "when ready, then one per finished request. One instruction runs at a time; others wait in\n"
      "a queue (beyond it: REJECTED). The kitchen stays as each run leaves it. On SIGINT/SIGTERM the\n"
      "running request ends CANCELED after its current step, the waiting ones at once. On SIGHUP,\n"
      "or when `saycan reload` asks over DDS (rt/saycan/reload), it reads --plugins DIR, the\n"
      "affordance model and the words learned for DIR's skills again and plans with them from the\n"
      "next request on, keeping the queue, and publishes the new skills; when a plugin or manifest\n"
      "fails to load, the skills in use stay and the reason goes to stderr (and to whoever asked).\n"
      "The planner's options (--mode, --step-limit, ...) are the defaults for requests\n"
      "that name none. With --security, a service identity for this robot id (saycan security\n"
      "add), cancels are honoured only from the identity that sent the request, or an operator\n"
      "with cancel-any, and reloads only from an operator.\n",
      join(
          {kDdsOptions,
           {
               {"robot-id", "ID", "the robot id this service answers for (default robot)"},
               {"log", "DIR",
                "append every request, step and status to DIR/ID.jsonl; a service started again on it answers FAILED "
                "for what was left running. One service per directory (DIR/serve.lock); a broken last line is moved to "
                "DIR/ID.jsonl.broken on restart"},
               {"log-max-mb", "X", "rotate the log past X MB (default 64): ID.jsonl.1 ... ID.jsonl.4"},
               {"queue", "N", "requests that may wait (default 16)"},
               {"step-pause", "S", "wait S seconds after each step, to watch a run step by step"},
               kRobotOption,
               kSceneOption,
               {"json", "", "the ready line and each finished request as JSON lines"},
           },
           kPlannerOptions}),
      run};
}

}  // namespace saycan::cli
