// saycan learn-skill: fits the value function to a skill it was not trained on, and teaches the
// language model the words of the plugged-in skills from their phrasings.
#include "affordance/learned_skill.hpp"
#include "affordance/metrics.hpp"
#include "affordance/model_file.hpp"
#include "affordance/rollout_collector.hpp"
#include "cli/cli.hpp"
#include "cli/planner_loading.hpp"
#include "cli/world_loading.hpp"
#include "planner/learned_words.hpp"
#include "planner/phrasing_adaptation.hpp"
#include "sim/kitchen.hpp"
#include "skills/plugin_loader.hpp"
#include "skills/skill_phrasings.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <thread>

namespace saycan::cli {
namespace {

// The value side: rollouts of the skill, its goal embedding fitted, the model written.
nlohmann::json learn_value(const Args& args, const std::string& text, const sim::Robot& robot, const sim::Scene& scene,
                           const skills::SkillRegistry& registry) {
  const auto& skill = registry.at(text);
  const std::string model_path = affordance_model_file(args, robot).string();
  const affordance::FeatureLayout layout(scene);
  auto file = load_affordance_model(model_path, robot, layout);

  affordance::CollectOptions options;
  options.rollouts = args.integer_or("rollouts", 400, 20, 1LL << 30);
  options.seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 40));
  options.threads =
      static_cast<int>(args.integer_or("threads", std::max(1U, std::thread::hardware_concurrency()), 1, 256));
  options.skills_per_state = 1;
  options.only = &skill;
  std::vector<affordance::RolloutSample> samples;
  affordance::collect_rollouts(
      robot, scene, registry, layout, options, [&](const affordance::RolloutSample& s) { samples.push_back(s); },
      [&](long long done) {
        if (!args.flag("quiet"))
          std::cerr << "\r\033[Krollouts of '" << text << "' " << done << "/" << options.rollouts << std::flush;
      });
  if (!args.flag("quiet")) std::cerr << "\r\033[K";

  // Even start states fit the embedding, odd ones judge it: the same kitchens never do both.
  const int k = file.model.embedding_size();
  std::vector<Eigen::Index> fit, judge;
  for (std::size_t i = 0; i < samples.size(); ++i)
    (samples[i].state_id % 2 == 0 ? fit : judge).push_back(static_cast<Eigen::Index>(i));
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
    throw std::runtime_error("all " + std::to_string(samples.size()) + " rollouts of '" + text + "' " +
                             (successes == 0 ? "failed" : "succeeded") +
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
  affordance::save_model(out, file.model, file.layout,
                         affordance::with_learned_embedding(file.metadata, text, learned));
  return {{"auc_before", before},
          {"auc_after", after},
          {"held_out_rollouts", judge.size()},
          {"success_rate", successes / static_cast<double>(samples.size())},
          {"out", out}};
}

bool has_phrasings(const std::vector<skills::SkillPhrasings>& phrasings, const std::string& skill) {
  return std::any_of(phrasings.begin(), phrasings.end(), [&](const auto& p) { return p.skill == skill; });
}

// The words' progress on stderr: each stage's count and, from its pace so far, the time it
// has left (a plugin with hundreds of phrasings a skill takes minutes).
std::function<void(const planner::AdaptationProgress&)> words_progress(const Args& args, const std::string& model) {
  if (args.flag("quiet")) return {};
  using Clock = std::chrono::steady_clock;
  struct Stage {
    bool fitting = false;
    Clock::time_point started = Clock::now(), shown{};
  };
  auto stage = std::make_shared<Stage>();
  const std::string name = std::filesystem::path(model).filename().string();
  return [stage, name](const planner::AdaptationProgress& p) {
    const auto now = Clock::now();
    if (p.fitting != stage->fitting) *stage = {p.fitting, now, {}};
    if (p.done < p.total && now - stage->shown < std::chrono::milliseconds(200)) return;
    stage->shown = now;
    const double spent = std::chrono::duration<double>(now - stage->started).count();
    const double left = spent / static_cast<double>(std::max<std::size_t>(p.done, 1)) *
                        static_cast<double>(p.total - std::min(p.done, p.total));
    std::cerr << "\r\033[Kwords for " << name << ": " << (p.fitting ? "fit iteration " : "dialogue ") << p.done << "/"
              << p.total << ", about " << static_cast<long long>(left + 0.5) << " s left" << std::flush;
    if (p.fitting && p.done == p.total) std::cerr << "\r\033[K" << std::flush;
  };
}

// The language side: the words of every phrased skill of the plugin directory (and of this one,
// and of those learned before), fitted together for each model and written beside the plugins.
nlohmann::json learn_words(const Args& args, const std::string& text, const std::filesystem::path& dir,
                           const sim::Robot& robot, const sim::Scene& scene, const skills::SkillRegistry& registry) {
  std::vector<skills::SkillPhrasings> phrasings;
  for (const auto& file : skills::plugin_files(dir, ".phrasings")) {
    for (auto& p : skills::load_phrasings(file, registry)) phrasings.push_back(std::move(p));
  }
  if (!has_phrasings(phrasings, text)) phrasings.push_back({text, {}});
  sim::Kitchen kitchen(robot, scene);
  const auto states = planner::varied_states(kitchen.symbolic(), scene, 240, 1);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& model_file : language_model_files(args)) {
    lm::LanguageModel model = lm::LanguageModel::load(model_file);
    const auto file = planner::words_file(dir, model_file);
    std::vector<skills::SkillPhrasings> these = phrasings;
    if (std::filesystem::exists(file)) {
      // Skills learned before keep their words while they are still registered.
      try {
        for (const auto& skill : planner::load_words(file, model).skills) {
          if (!has_phrasings(these, skill) && registry.find(skill)) these.push_back({skill, {}});
        }
      } catch (const planner::WordsFileError& e) {
        std::cerr << "saycan learn-skill: replacing " << e.what() << "\n";
      }
    }
    const auto adapted =
        planner::adapt_to_phrasings(model, registry, scene, these, states, {}, words_progress(args, model_file));
    std::vector<std::string> skills;
    for (const auto& p : these) skills.push_back(p.skill);
    planner::save_words(file, model, adapted.rows, skills);
    out.push_back({{"model", model_file},
                   {"words", adapted.words},
                   {"skills", skills},
                   {"dialogues", adapted.dialogues},
                   {"positions", adapted.positions},
                   {"loss_before", adapted.loss_before},
                   {"loss_after", adapted.loss_after},
                   {"out", file.string()}});
  }
  return out;
}

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("give the skill's text, quoted, e.g. \"wipe the table\"");
  const std::string text = args.positional().front();
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  const auto registry = load_skills(args, scene, "learn-skill");
  const auto dir = args.value("plugins");
  registry.at(text);  // an unknown skill is refused before any work
  nlohmann::json result = {{"skill", text}};
  if (!args.flag("words-only")) result["value"] = learn_value(args, text, robot, scene, registry);
  if (dir) result["words"] = learn_words(args, text, *dir, robot, scene, registry);
  if (args.flag("json")) {
    std::cout << result.dump(2) << "\n";
    return 0;
  }
  if (result.contains("value")) {
    const auto& v = result["value"];
    std::cout << std::fixed << std::setprecision(3) << "'" << text << "': AUC " << v["auc_before"].get<double>()
              << " before (zero-shot from its features), " << v["auc_after"].get<double>() << " after, on "
              << v["held_out_rollouts"].get<std::size_t>() << " held-out rollouts (" << std::setprecision(0)
              << 100.0 * v["success_rate"].get<double>() << "% of all succeeded); wrote " << v["out"].get<std::string>()
              << "\n";
  }
  if (result.contains("words")) {
    for (const auto& w : result["words"]) {
      std::cout << std::fixed << std::setprecision(3) << "words of " << w["skills"].size() << " plugged-in skills for "
                << w["model"].get<std::string>() << ": " << w["words"].size() << " tokens fitted on "
                << w["positions"].get<std::size_t>() << " positions of " << w["dialogues"].get<std::size_t>()
                << " dialogues, loss " << w["loss_before"].get<double>() << " -> " << w["loss_after"].get<double>()
                << " nats; wrote " << w["out"].get<std::string>() << "\n";
    }
  }
  return 0;
}

}  // namespace

Command learn_skill_command() {
  return {"learn-skill", "fit the value function and the language model to a plugged-in skill",
          "usage: saycan learn-skill TEXT [--plugins DIR] [--rollouts N] [--affordance MODEL] [--out MODEL]\n"
          "                          [--model GGUF[,GGUF]] [--words-only]\n"
          "\n"
          "The value: rolls out the skill TEXT (half of the time from kitchens where its text is\n"
          "possible) and fits its goal embedding with the state stream fixed. Reports its ROC AUC on\n"
          "held-out rollouts before (zero-shot, from its features) and after, and writes the model\n"
          "with the learned embedding, which everything scoring skills with that model then uses.\n"
          "\n"
          "The words, with --plugins DIR: teaches the language model to say the plugged-in skills\n"
          "after the requests their authors give in DIR/*.phrasings (TEXT, and every skill learned\n"
          "before, at least after its own text), in a minute or two for a few skills, showing its\n"
          "progress. Only the output rows of the skills' new tokens are fitted; they are written to\n"
          "DIR/<model>.words, which every command planning with that model and --plugins DIR applies.\n",
          join({{
                    {"plugins", "DIR", "plugin directory that provides the skill (and gets the words)"},
                    {"rollouts", "N", "rollouts of the skill (default 400)"},
                    {"affordance", "MODEL",
                     "the value model to start from, trained for the robot (default: the one its profile names)"},
                    {"out", "MODEL", "where to write it (default: MODEL itself, replaced atomically)"},
                    {"words-only", "", "only the words: no rollouts, the value model untouched"},
                    {"seed", "S", "seed of the kitchens (default 1)"},
                    {"threads", "T", "worker threads (default: one per core)"},
                    {"json", "", "the result as one JSON object"},
                    kQuietOption,
                },
                {kModelOption},
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
