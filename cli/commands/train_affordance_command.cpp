// saycan train-affordance: fits the UVFA value function to rollout data.
#include "affordance/dataset.hpp"
#include "affordance/features.hpp"
#include "affordance/model_file.hpp"
#include "affordance/model_robot.hpp"
#include "affordance/rollout_file.hpp"
#include "affordance/trainer.hpp"
#include "cli/cli.hpp"
#include "cli/world_loading.hpp"
#include "sim/robot_identity.hpp"
#include "skills/builtin_skills.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <numeric>

namespace saycan::cli {
namespace {

int run(const Args& args) {
  const auto data_path = args.value("data");
  const auto out = args.value("out");
  if (!data_path || !out) throw UsageError("--data FILE and --out MODEL are required");
  const auto seed = static_cast<std::uint64_t>(args.integer_or("seed", 1, 0, 1LL << 40));
  const std::string recipe = args.value_or("recipe", "bce");
  if (recipe != "bce" && recipe != "two-stage") throw UsageError("--recipe is bce or two-stage, not '" + recipe + "'");
  const double validation_share = args.number_or("validation", 0.15, 0.01, 0.9);
  const bool quiet = args.flag("quiet");

  const auto scene = load_scene(args);
  const affordance::FeatureLayout layout(scene);
  skills::SkillRegistry registry;
  skills::register_builtin_skills(registry, scene);
  affordance::RolloutReader reader(*data_path);
  reader.require_layout(layout.describe());
  // The model records the rollouts' robot as the one it drives; --robot guards against a mix-up.
  const auto loaded = load_robot(args);
  const auto robot = sim::robot_identity(loaded);
  if (reader.robot() != robot)
    throw affordance::RolloutFileError(
        *data_path, "the rollouts are of robot " + reader.robot().describe() + ", not of robot " + robot.describe() +
                        " of " + loaded.profile.file.string() + "; give --robot the profile they were collected with");
  if (reader.ignored_tail_bytes() > 0) std::cerr << "saycan train-affordance: " << reader.tail_message() << "\n";
  // Worker threads append in the order they finish; sorted by start state, the same data
  // trains the same model whatever the file's order.
  const auto& all = reader.dataset();
  std::vector<Eigen::Index> order(static_cast<std::size_t>(all.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return all.state_ids[static_cast<std::size_t>(a)] < all.state_ids[static_cast<std::size_t>(b)];
  });
  auto [train, validation] = affordance::split_by_state(affordance::select_rows(all, order), validation_share, seed);
  if (train.size() == 0 || validation.size() == 0)
    throw std::runtime_error("too few rollouts in " + *data_path + " to train and validate");

  affordance::UvfaShape shape;
  shape.state_dim = layout.state_size();
  shape.goal_dim = layout.goal_size();
  shape.state_hidden = {64, 64};
  shape.goal_hidden = {64, 64};
  shape.embedding = 32;
  affordance::UvfaModel model(shape, seed);

  affordance::TrainOptions options;
  options.seed = seed;
  options.max_epochs = static_cast<int>(args.integer_or("epochs", 200, 1, 100000));
  options.on_epoch = [&](const affordance::EpochReport& e) {
    if (!quiet) {
      std::cerr << std::fixed << std::setprecision(4) << e.phase << " epoch " << e.epoch << ": train " << e.train_loss
                << ", validation BCE " << e.val_loss << ", AUC " << e.val_auc << (e.best ? " *" : "") << "\n";
    }
  };
  const auto began = std::chrono::steady_clock::now();
  if (recipe == "bce") {
    affordance::train_bce(model, train, validation, options);
  } else {
    // The factorisation's rows are what the state stream reads: one start state as seen for
    // one object (the streams are object-centric), so the key is the pair.
    for (auto* part : {&train, &validation}) {
      for (std::size_t i = 0; i < part->state_ids.size(); ++i) {
        const auto& goal = registry.entries().at(static_cast<std::size_t>(part->goal_ids[i])).skill->goal();
        int slot = 0;
        for (std::size_t o = 0; o < scene.objects().size(); ++o)
          slot = goal.object && scene.objects()[o].name == goal.object->name ? static_cast<int>(o) + 1 : slot;
        part->state_ids[i] = part->state_ids[i] * 64 + slot;
      }
    }
    affordance::TwoStageOptions two;
    two.factorization.seed = seed;
    two.regression = options;
    two.fine_tuning = options;
    affordance::train_two_stage(model, train, validation, two);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  const auto e = affordance::evaluate(model, validation);
  const nlohmann::json metadata = {{"recipe", recipe},
                                   {affordance::kModelRobotKey, sim::robot_identity_json(robot)},
                                   {"seed", seed},
                                   {"train_samples", train.size()},
                                   {"validation_samples", validation.size()},
                                   {"validation_auc", e.auc}};
  affordance::save_model(*out, model, layout.describe(), metadata.dump());
  if (args.flag("json")) {
    std::cout << nlohmann::json{{"recipe", recipe},
                                {"train_samples", train.size()},
                                {"validation_samples", validation.size()},
                                {"seconds", seconds},
                                {"validation", {{"auc", e.auc}, {"ece", e.ece}, {"brier", e.brier}, {"bce", e.bce}}},
                                {"out", *out}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::cout << std::fixed << std::setprecision(3) << "trained (" << recipe << ") on " << train.size() << " rollouts in "
            << std::setprecision(1) << seconds << " s; held-out " << validation.size() << ": AUC "
            << std::setprecision(3) << e.auc << ", ECE " << e.ece << ", Brier " << e.brier << "; wrote " << *out
            << "\n";
  return 0;
}

}  // namespace

Command train_affordance_command() {
  return {
      "train-affordance", "train the UVFA affordance model on rollout data",
      "usage: saycan train-affordance --data FILE --out MODEL [--seed S] [--recipe bce|two-stage] [--epochs N]\n"
      "\n"
      "Fits V(s, g) = sigmoid(phi(s) . psi(g) + b) to the rollouts in FILE, keeping a share of the\n"
      "start states out for validation (progress per epoch on stderr; training stops when the\n"
      "validation loss stops improving), and writes the model file MODEL. The rollouts must be\n"
      "of the robot of --robot; MODEL records it as the robot it drives.\n",
      join(
          {{
               {"data", "FILE", "rollouts from `saycan collect`"},
               {"out", "MODEL", "the model file to write (.uvfa)"},
               {"seed", "S", "initialisation, split and minibatch order (default 1)"},
               {"recipe", "R",
                "bce: end to end on binary cross-entropy (default); two-stage: factor the state x goal matrix, regress "
                "the streams onto it, then fine-tune"},
               {"epochs", "N", "at most (default 200)"},
               {"validation", "F", "share of start states held out (default 0.15)"},
               {"json", "", "the summary as one JSON object"},
               kQuietOption,
           },
           kWorldOptions}),
      run};
}

}  // namespace saycan::cli
