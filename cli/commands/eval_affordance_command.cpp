// saycan eval-affordance: the affordance model against fresh rollouts it never saw.
#include "affordance/affordance_scorer.hpp"
#include "affordance/learned_skill.hpp"
#include "affordance/metrics.hpp"
#include "affordance/rollout_collector.hpp"
#include "bench/statistics.hpp"
#include "cli/cli.hpp"
#include "cli/figure_floors.hpp"
#include "cli/planner_loading.hpp"
#include "cli/world_loading.hpp"
#include "skills/builtin_skills.hpp"
#include "skills/skill_family.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <thread>

namespace saycan::cli {
namespace {

// Far from the seeds training recipes use, so that no evaluation kitchen was trained on.
constexpr long long kEvaluationSeed = 7000001;
constexpr int kScoredStates = 400;
constexpr float kNotRuledOut = 0.05f;  // a V above it can beat a skill the LM gives twenty times the mass

// The skills whose executors fail at once on what the gripper holds: a pick or a drawer with a
// full hand, a put down of what it does not hold.
bool ruled_out_by_the_hand(const skills::GoalDescriptor& goal, const std::optional<std::string>& held) {
  namespace family = skills::family;
  if (goal.family == family::kPick || goal.family == family::kOpenDrawer || goal.family == family::kCloseDrawer)
    return held.has_value();
  if (goal.family == family::kPutDown) return !goal.object || held != goal.object->name;
  return false;
}

// Of the values of skills that cannot succeed: the share above kNotRuledOut and the 99th percentile.
nlohmann::json ruled_out_summary(std::vector<float> values) {
  std::sort(values.begin(), values.end());
  const auto over = std::count_if(values.begin(), values.end(), [](float v) { return v > kNotRuledOut; });
  return {{"n", values.size()},
          {"share_above", values.empty() ? 0.0 : static_cast<double>(over) / static_cast<double>(values.size())},
          {"p99", values.empty() ? 0.0 : values[std::min(values.size() - 1, values.size() * 99 / 100)]}};
}

int run(const Args& args) {
  const auto model_path = args.value("model");
  if (!model_path) throw UsageError("--model MODEL is required");
  const FigureFloors floors(args);
  const auto robot = load_robot(args);
  const auto scene = load_scene(args);
  const affordance::FeatureLayout layout(scene);
  auto file = load_affordance_model(*model_path, robot, layout);
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  std::set<std::string> unseen;
  {
    std::stringstream in(args.value_or("unseen", ""));
    for (std::string name; std::getline(in, name, ',');) {
      if (!name.empty()) unseen.insert(scene.object(name).name);
    }
  }

  affordance::CollectOptions options;
  options.rollouts = args.integer_or("rollouts", 4000, 10, 1LL << 40);
  options.seed = static_cast<std::uint64_t>(args.integer_or("seed", kEvaluationSeed, 0, 1LL << 40));
  options.threads =
      static_cast<int>(args.integer_or("threads", std::max(1U, std::thread::hardware_concurrency()), 1, 256));
  const bool quiet = args.flag("quiet");
  std::vector<float> seen_scores, seen_labels, unseen_scores, unseen_labels;
  std::map<std::string, std::pair<std::vector<float>, std::vector<float>>> by_family;  // seen goals only
  Eigen::VectorXf phi, psi;
  affordance::collect_rollouts(
      robot, scene, registry, layout, options,
      [&](const affordance::RolloutSample& s) {
        file.model.embed_state(s.state.data(), phi);
        file.model.embed_goal(s.goal.data(), psi);
        const auto& goal = registry.entries().at(static_cast<std::size_t>(s.goal_id)).skill->goal();
        const bool held_out = goal.object && unseen.count(goal.object->name);
        (held_out ? unseen_scores : seen_scores).push_back(file.model.value(phi, psi));
        (held_out ? unseen_labels : seen_labels).push_back(s.success ? 1.0f : 0.0f);
        if (!held_out) {
          by_family[goal.family].first.push_back(seen_scores.back());
          by_family[goal.family].second.push_back(seen_labels.back());
        }
      },
      [&](long long done) {
        if (!quiet) std::cerr << "\r\033[Kevaluation rollouts " << done << "/" << options.rollouts << std::flush;
      });
  if (!quiet) std::cerr << "\r\033[K";

  // Scoring every skill at one state, features included, over fresh random kitchens, as the
  // planner does. At every step it also scores the skills the gripper rules out, which the
  // rollouts above seldom try; without a Scene line only V keeps it from choosing them.
  affordance::AffordanceScorer scorer(file.model, layout, registry, affordance::learned_embeddings(file.metadata));
  std::vector<double> micros;
  std::map<std::string, std::vector<float>> ruled_out;  // by family
  for (int k = 0; k < kScoredStates; ++k) {
    sim::Kitchen kitchen(robot, scene, options.seed + 17 + static_cast<std::uint64_t>(k));
    kitchen.randomize();
    const auto t0 = std::chrono::steady_clock::now();
    const auto& values = scorer.score(kitchen);
    micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    if (values.size() != static_cast<Eigen::Index>(registry.size()))
      throw std::logic_error("scorer returned the wrong number of values");
    for (std::size_t i = 0; i < registry.size(); ++i) {
      const auto& goal = registry.entries()[i].skill->goal();
      if (ruled_out_by_the_hand(goal, kitchen.sim().held()))
        ruled_out[goal.family].push_back(values[static_cast<Eigen::Index>(i)]);
    }
  }

  nlohmann::json out = {
      {"auc_seen", affordance::roc_auc(seen_scores, seen_labels)},
      {"ece", affordance::expected_calibration_error(seen_scores, seen_labels, 10)},
      {"brier", affordance::brier_score(seen_scores, seen_labels)},
      {"infer_us_all_skills", bench::median(micros)},
      {"rollouts_seen", seen_scores.size()},
      {"success_rate_seen",
       seen_labels.empty() ? 0.0 : std::accumulate(seen_labels.begin(), seen_labels.end(), 0.0) / seen_labels.size()},
      {"seed", options.seed},
      {"model", *model_path},
  };
  // Families that always or never succeed have no AUC; the others say where the model is weak.
  for (const auto& [family, sl] : by_family) {
    const auto& [scores, labels] = sl;
    const double positives = std::accumulate(labels.begin(), labels.end(), 0.0);
    if (positives > 0 && positives < static_cast<double>(labels.size()))
      out["auc_by_family"][family] = affordance::roc_auc(scores, labels);
  }
  std::vector<float> all_ruled_out;
  for (const auto& [family, values] : ruled_out) {
    out["ruled_out_by_family"][family] = ruled_out_summary(values);
    all_ruled_out.insert(all_ruled_out.end(), values.begin(), values.end());
  }
  out["ruled_out"] = ruled_out_summary(all_ruled_out);
  if (!unseen.empty()) {
    out["auc_unseen_goals"] = affordance::roc_auc(unseen_scores, unseen_labels);
    out["rollouts_unseen"] = unseen_scores.size();
    out["unseen_objects"] = unseen;
  }
  if (args.flag("json")) {
    std::cout << out.dump(2) << "\n";
    floors.check(out);
    return 0;
  }
  std::cout << std::fixed << std::setprecision(3) << "auc_seen            " << out["auc_seen"].get<double>() << " ("
            << seen_scores.size() << " rollouts)\n";
  if (!unseen.empty())
    std::cout << "auc_unseen_goals    " << out["auc_unseen_goals"].get<double>() << " (" << unseen_scores.size()
              << " rollouts)\n";
  std::cout << "ece                 " << out["ece"].get<double>() << "\nbrier               "
            << out["brier"].get<double>() << "\n"
            << std::setprecision(1) << "infer_us_all_skills " << out["infer_us_all_skills"].get<double>() << "\n";
  if (out.contains("auc_by_family")) {
    std::cout << std::setprecision(3) << "auc by family      ";
    for (const auto& [family, auc] : out["auc_by_family"].items())
      std::cout << " " << family << " " << auc.get<double>();
    std::cout << "\n";
  }
  const auto share = [](const nlohmann::json& j) { return j["share_above"].get<double>(); };
  std::cout << "ruled out by hand   " << share(out["ruled_out"]) << " of " << out["ruled_out"]["n"].get<std::size_t>()
            << " above V " << std::setprecision(2) << kNotRuledOut << std::setprecision(3) << ", p99 "
            << out["ruled_out"]["p99"].get<double>() << "; by family";
  for (const auto& [family, j] : out["ruled_out_by_family"].items()) std::cout << " " << family << " " << share(j);
  std::cout << "\n";
  floors.check(out);
  return 0;
}

}  // namespace

Command eval_affordance_command() {
  return {"eval-affordance", "evaluate an affordance model on fresh rollouts",
          "usage: saycan eval-affordance --model MODEL [--rollouts N] [--seed S] [--unseen OBJECTS] [--json]\n"
          "                              [--min KEY=VALUE]\n"
          "\n"
          "Rolls out the skills of the robot (--robot, which MODEL must be trained for) in fresh\n"
          "random kitchens (a seed no training recipe uses) and compares the model's values with\n"
          "what happened: ROC AUC, expected calibration error (10 bins), Brier score, and the median\n"
          "time to score every skill at one state. Also, at 400 fresh states, the values of the\n"
          "skills the gripper rules out (a pick or a drawer with a full hand, a put down of what it\n"
          "does not hold): the share above 0.05 and the 99th percentile.\n",
          join({{
                    {"model", "MODEL", "the .uvfa file"},
                    {"rollouts", "N", "evaluation rollouts (default 4000)"},
                    {"seed", "S", "their seed (default 7000001)"},
                    {"unseen", "OBJECTS",
                     "comma-separated objects the model was trained without: their skills are scored apart, as "
                     "auc_unseen_goals"},
                    {"threads", "T", "worker threads (default: one per core)"},
                    {"json", "",
                     "{\"auc_seen\", \"auc_unseen_goals\", \"ece\", \"brier\", \"infer_us_all_skills\", \"ruled_out\": "
                     "{\"n\", \"share_above\", \"p99\"}, \"ruled_out_by_family\", ...}"},
                    kQuietOption,
                    min_option("auc_by_family.pick"),
                },
                kWorldOptions}),
          run};
}

}  // namespace saycan::cli
