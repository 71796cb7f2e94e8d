// saycan learn-skill: fits the value function to a skill it was not trained on.
#include "affordance/learned_skill.hpp"
#include "affordance/metrics.hpp"
#include "affordance/model_file.hpp"
#include "affordance/rollout_collector.hpp"
#include "service/cli.hpp"
#include "service/plugin_vetting.hpp"
#include "service/world_loading.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/plugin_loader.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <thread>

namespace saycan::cli {
namespace {

int run(const std::vector<std::string>& words) {
  const Args args(words, {"json", "quiet"}, {"robot", "scene", "model", "out", "plugins", "rollouts", "seed", "threads"});
  if (args.positional().size() != 1) throw UsageError("give the skill's text, quoted, e.g. \"wipe the table\"");
  const std::string text = args.positional().front();
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  if (const auto dir = args.value("plugins")) {
    for (const auto& s : skills::load_plugin_directory(*dir, registry, scene, child_process_vetter(args)).skipped) std::cerr << "saycan learn-skill: skipped " << s.error << "\n";
  }
  const auto& skill = registry.at(text);
  const std::string model_path = args.value_or("model", (sim::models_dir() / "affordance.uvfa").string());
  const affordance::FeatureLayout layout(scene);
  auto file = affordance::load_model(model_path, layout.describe());

  affordance::CollectOptions options;
  options.rollouts = args.integer_or("rollouts", 400, 20, 1LL << 30);
  options.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 40));
  options.threads = static_cast<int>(args.integer_or("threads", std::max(1U, std::thread::hardware_concurrency()), 1, 256));
  options.skills_per_state = 1;
  options.only = &skill;
  std::vector<affordance::RolloutSample> samples;
  affordance::collect_rollouts(robot, scene, registry, layout, options, [&](const affordance::RolloutSample& s) { samples.push_back(s); },
                               [&](long long done) {
                                 if (!args.flag("quiet")) std::cerr << "\r\033[Krollouts of '" << text << "' " << done << "/" << options.rollouts << std::flush;
                               });
  if (!args.flag("quiet")) std::cerr << "\r\033[K";

  // Even start states fit the embedding, odd ones judge it: the same kitchens never do both.
  const int k = file.model.embedding_size();
  std::vector<Eigen::Index> fit, judge;
  for (std::size_t i = 0; i < samples.size(); ++i) (samples[i].state_id % 2 == 0 ? fit : judge).push_back(static_cast<Eigen::Index>(i));
  auto embed = [&](const std::vector<Eigen::Index>& rows, Eigen::MatrixXf& phi, Eigen::VectorXf& labels) {
    phi.resize(static_cast<Eigen::Index>(rows.size()), k);
    labels.resize(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto& s = samples[static_cast<std::size_t>(rows[r])];
      phi.row(static_cast<Eigen::Index>(r)) = file.model.embed_state(s.state.data()).transpose();
      labels[static_cast<Eigen::Index>(r)] = s.success ? 1.0f : 0.0f;
    }
  };
  Eigen::MatrixXf phi_fit, phi_judge;
  Eigen::VectorXf y_fit, y_judge;
  embed(fit, phi_fit, y_fit);
  embed(judge, phi_judge, y_judge);
  const double successes = y_fit.sum() + y_judge.sum();
  if (successes == 0 || successes == static_cast<double>(samples.size())) {
    throw std::runtime_error("all " + std::to_string(samples.size()) + " rollouts of '" + text + "' " + (successes == 0 ? "failed" : "succeeded") +
                             ": nothing to learn from (try more --rollouts)");
  }
  const auto features = layout.goal(skill.goal());
  const Eigen::VectorXf zero_shot = file.model.embed_goal(features.data());
  auto auc = [&](const Eigen::VectorXf& psi) {
    const Eigen::VectorXf scores = ((phi_judge * psi).array() + file.model.bias()).matrix();
    return affordance::roc_auc(std::span<const float>(scores.data(), static_cast<std::size_t>(scores.size())),
                               std::span<const float>(y_judge.data(), static_cast<std::size_t>(y_judge.size())));
  };
  const Eigen::VectorXf learned = affordance::fit_goal_embedding(phi_fit, y_fit, file.model.bias(), zero_shot);
  const double before = auc(zero_shot), after = auc(learned);

  const std::string out = args.value_or("out", model_path);
  affordance::save_model(out, file.model, file.layout, affordance::with_learned_embedding(file.metadata, text, learned));
  if (args.flag("json")) {
    std::cout << nlohmann::json{{"skill", text}, {"auc_before", before}, {"auc_after", after}, {"held_out_rollouts", judge.size()},
                                {"success_rate", successes / static_cast<double>(samples.size())}, {"out", out}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::cout << std::fixed << std::setprecision(3) << "'" << text << "': AUC " << before << " before (zero-shot from its features), " << after
            << " after, on " << judge.size() << " held-out rollouts (" << std::setprecision(0) << 100.0 * successes / samples.size()
            << "% of all succeeded); wrote " << out << "\n";
  return 0;
}

}  // namespace

Command learn_skill_command() {
  return {"learn-skill", "fit the affordance model to a plugged-in skill from its rollouts",
          "usage: saycan learn-skill TEXT [--plugins DIR] [--rollouts N] [--model MODEL] [--out MODEL]\n"
          "\n"
          "Rolls out the skill TEXT (half of the time from kitchens where its text is possible) and\n"
          "fits its goal embedding with the state stream fixed. Reports its ROC AUC on held-out\n"
          "rollouts before (zero-shot, from its features) and after, and writes the model with the\n"
          "learned embedding, which everything scoring skills with that model then uses.\n"
          "\n"
          "  --plugins DIR   plugin directory that provides the skill\n"
          "  --rollouts N    rollouts of the skill (default 400)\n"
          "  --model MODEL   the model to start from (default models/affordance.uvfa)\n"
          "  --out MODEL     where to write it (default: MODEL itself, replaced atomically)\n"
          "  --seed S        seed of the kitchens (default 1)\n"
          "  --threads T     worker threads (default: one per core)\n"
          "  --json          the result as one JSON object\n"
          "  --quiet         no progress on stderr\n" +
              std::string(kWorldOptionsHelp),
          run};
}

}  // namespace saycan::cli
