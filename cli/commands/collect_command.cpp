// saycan collect: rollouts of the real skills from random kitchens, for the value function.
#include "affordance/rollout_collector.hpp"
#include "affordance/rollout_file.hpp"
#include "cli/cli.hpp"
#include "cli/world_loading.hpp"
#include "sim/robot_identity.hpp"
#include "skills/builtin_skills.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <thread>

namespace saycan::cli {
namespace {

int run(const Args& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE is required");
  affordance::CollectOptions options;
  options.rollouts = args.integer_or("rollouts", options.rollouts, 1, 1LL << 40);
  options.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 40));
  options.threads =
      static_cast<int>(args.integer_or("threads", std::max(1U, std::thread::hardware_concurrency()), 1, 256));
  options.skills_per_state = static_cast<int>(args.integer_or("skills-per-state", options.skills_per_state, 1, 53));
  options.possible_share = args.number_or("possible-share", options.possible_share, 0.0, 1.0);
  options.noise = !args.flag("no-noise");
  options.excluded_objects = args.names("exclude");
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  for (const auto& name : options.excluded_objects) scene.object(name);  // a typo is an error, not a silent no-op
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  const affordance::FeatureLayout layout(scene);

  affordance::RolloutWriter writer(
      *out, layout.describe(), sim::robot_identity(robot), layout.state_size(), layout.goal_size(),
      args.flag("resume") ? affordance::RolloutWriter::Mode::resume : affordance::RolloutWriter::Mode::create);
  const auto already = static_cast<long long>(writer.records());
  if (already > 0) {
    // Continuing after an interruption: the states already drawn are not drawn again.
    options.seed += static_cast<std::uint64_t>(already) * 7919ULL;
    options.rollouts = std::max(0LL, options.rollouts - already);
  }
  const bool quiet = args.flag("quiet");
  const auto began = std::chrono::steady_clock::now();
  const auto report = affordance::collect_rollouts(
      robot, scene, registry, layout, options,
      [&](const affordance::RolloutSample& s) {
        writer.append(s.state, s.goal, s.success, static_cast<float>(s.duration), s.goal_id, s.state_id);
      },
      [&](long long done) {
        if (quiet) return;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
        std::cerr << "\r\033[Kcollected " << done << "/" << options.rollouts << " (" << std::fixed
                  << std::setprecision(0) << done / std::max(seconds, 1e-9) << " rollouts/s)" << std::flush;
      });
  writer.close();
  if (!quiet) std::cerr << "\r\033[K";
  if (args.flag("json")) {
    std::cout << nlohmann::json{{"rollouts", report.rollouts},
                                {"successes", report.successes},
                                {"seconds", report.seconds},
                                {"rollouts_per_second", report.rollouts / std::max(report.seconds, 1e-9)},
                                {"threads", options.threads},
                                {"records", writer.records()},
                                {"out", *out}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::cout << std::fixed << std::setprecision(1) << "collected " << report.rollouts << " rollouts in "
            << report.seconds << " s (" << report.rollouts / std::max(report.seconds, 1e-9) << " rollouts/s on "
            << options.threads << " threads), " << std::setprecision(0)
            << 100.0 * report.successes / std::max(1LL, report.rollouts) << "% succeeded; " << writer.records()
            << " records in " << *out << "\n";
  return 0;
}

}  // namespace

Command collect_command() {
  return {"collect", "roll out skills in random kitchens to make affordance training data",
          "usage: saycan collect --rollouts N --out FILE [--seed S] [--threads T] [--exclude OBJECTS] [--resume]\n"
          "\n"
          "Draws random kitchens (seeded), attempts skills from each with their real executors and\n"
          "the noise model on, and appends one record per attempt to FILE: the state and goal\n"
          "features, success and the simulated duration. FILE records the robot (--robot) whose\n"
          "skills made them, which the model trained on it records in turn. Every record is on\n"
          "disk when written: a file cut short by a kill stays readable up to its last whole\n"
          "record, and --resume continues it (a file of another robot is refused).\n",
          join({{
                    {"rollouts", "N", "attempts in all (default 1000)"},
                    {"out", "FILE", "the rollout file to write"},
                    {"seed", "S", "seed of the kitchens and the skills drawn (default 1)"},
                    {"threads", "T", "worker threads (default: one per core)"},
                    {"skills-per-state", "K", "attempts from each random kitchen (default 4)"},
                    {"possible-share", "F",
                     "the share of attempts drawn among the skills whose ideal effect is possible in the kitchen; the "
                     "others among all (default 0.8)"},
                    {"exclude", "OBJECTS", "comma-separated objects whose skills are never tried (held out)"},
                    {"no-noise", "", "exact execution"},
                    {"resume", "", "append to FILE after what it holds"},
                    {"json", "", "the summary as one JSON object"},
                    kQuietOption,
                },
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
