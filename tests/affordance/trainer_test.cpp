// The trainer on a synthetic UVFA problem: a skill succeeds when the goal's object fits the
// free space of the state (success = goal "size" < state "free space"), with distractor
// features on both sides. The dot-product form can express it exactly (φ = a·(free, 1),
// ψ = (1, −size)), so a working trainer must find it, and because it is a rule over goal
// features, it must hold for goals never seen in training.
#include "affordance/trainer.hpp"

#include "affordance/seeded_random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace saycan::affordance;

constexpr int kStateDim = 8;  // free space, 7 distractors
constexpr int kGoalDim = 6;   // size, a one-hot "kind" of 3, 2 distractors

struct Goals {
  Eigen::MatrixXf features;  // one goal per row
  std::vector<std::int32_t> ids;
};

Goals make_goals(int n, std::int32_t first_id, SeededRandom& rng) {
  Goals g{Eigen::MatrixXf::Zero(n, kGoalDim), {}};
  for (int i = 0; i < n; ++i) {
    g.features(i, 0) = static_cast<float>(0.05 + 0.9 * rng.uniform());
    g.features(i, 1 + static_cast<int>(rng.below(3))) = 1.0f;
    g.features(i, 4) = static_cast<float>(rng.uniform());
    g.features(i, 5) = static_cast<float>(rng.normal());
    g.ids.push_back(first_id + i);
  }
  return g;
}

// `states` random states, each attempted with `per_state` random goals of `goals`.
Dataset make_data(const Goals& goals, int states, int per_state, std::int64_t first_state_id, SeededRandom& rng) {
  const int n = states * per_state;
  Dataset d;
  d.states.resize(n, kStateDim);
  d.goals.resize(n, kGoalDim);
  d.labels.resize(n);
  d.durations = Eigen::VectorXf::Ones(n);
  for (int s = 0; s < states; ++s) {
    Eigen::VectorXf state(kStateDim);
    for (int c = 0; c < kStateDim; ++c) state(c) = static_cast<float>(c == 0 ? rng.uniform() : rng.normal());
    for (int k = 0; k < per_state; ++k) {
      const int row = s * per_state + k;
      const auto g = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(goals.features.rows())));
      d.states.row(row) = state.transpose();
      d.goals.row(row) = goals.features.row(g);
      d.labels(row) = goals.features(g, 0) < state(0) ? 1.0f : 0.0f;
      d.goal_ids.push_back(goals.ids[static_cast<std::size_t>(g)]);
      d.state_ids.push_back(first_state_id + s);
    }
  }
  return d;
}

struct Problem {
  Dataset train, validation, unseen_goals;
};

Problem make_problem() {
  SeededRandom rng(2024);
  const Goals seen = make_goals(30, 0, rng);
  const Goals unseen = make_goals(10, 1000, rng);
  auto [train, validation] = split_by_state(make_data(seen, 1500, 3, 0, rng), 0.2, 5);
  return {std::move(train), std::move(validation), make_data(unseen, 400, 3, 100000, rng)};
}

UvfaModel small_model(std::uint64_t seed = 1) {
  return UvfaModel(
      UvfaShape{
          .state_dim = kStateDim, .goal_dim = kGoalDim, .state_hidden = {32, 32}, .goal_hidden = {32}, .embedding = 8},
      seed);
}

TrainOptions quick_options() {
  TrainOptions o;
  o.max_epochs = 60;
  o.batch_size = 64;
  o.adam.learning_rate = 3e-3f;
  o.patience = 8;
  return o;
}

TEST(Trainer, BceWithLogitsIsStable) {
  EXPECT_NEAR(bce_with_logits(0.0f, 1.0f), std::log(2.0), 1e-9);
  EXPECT_NEAR(bce_with_logits(100.0f, 1.0f), 0.0, 1e-12);
  EXPECT_NEAR(bce_with_logits(100.0f, 0.0f), 100.0, 1e-9);
  EXPECT_NEAR(bce_with_logits(-100.0f, 1.0f), 100.0, 1e-9);
  EXPECT_NEAR(bce_with_logits(2.0f, 0.25f), 0.75 * 2.0 + std::log1p(std::exp(-2.0)) - 0.0, 1e-6);
}

TEST(Trainer, SplitByStateKeepsEachStateOnOneSide) {
  const Problem p = make_problem();
  EXPECT_EQ(p.train.size() + p.validation.size(), 4500);
  EXPECT_NEAR(static_cast<double>(p.validation.size()) / 4500.0, 0.2, 0.01);
  std::set<std::int64_t> train_states(p.train.state_ids.begin(), p.train.state_ids.end());
  for (auto id : p.validation.state_ids) EXPECT_EQ(train_states.count(id), 0u);
}

TEST(Trainer, LearnsTheSyntheticProblemAndGeneralisesToUnseenGoals) {
  const Problem p = make_problem();
  UvfaModel model = small_model();
  std::vector<EpochReport> reports;
  TrainOptions o = quick_options();
  o.on_epoch = [&](const EpochReport& r) { reports.push_back(r); };
  const TrainResult r = train_bce(model, p.train, p.validation, o);

  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.size(), r.history.size());
  for (std::size_t i = 0; i < reports.size(); ++i) {
    EXPECT_EQ(reports[i].epoch, static_cast<int>(i) + 1);
    EXPECT_EQ(reports[i].phase, "bce");
  }
  EXPECT_LT(reports.back().train_loss, reports.front().train_loss);
  EXPECT_GT(r.best_val_auc, 0.95);
  // The model was left at its best epoch.
  const Evaluation val = evaluate(model, p.validation);
  EXPECT_DOUBLE_EQ(val.bce, r.best_val_loss);
  EXPECT_GT(val.auc, 0.95);
  const Evaluation unseen = evaluate(model, p.unseen_goals);
  EXPECT_GT(unseen.auc, 0.95) << "on goals never seen in training";
  EXPECT_LT(unseen.brier, 0.1);
}

TEST(Trainer, IsDeterministicForASeed) {
  const Problem p = make_problem();
  TrainOptions o = quick_options();
  o.max_epochs = 3;
  UvfaModel a = small_model(), b = small_model();
  train_bce(a, p.train, p.validation, o);
  train_bce(b, p.train, p.validation, o);
  EXPECT_EQ(a.state_stream().layers()[0].weight, b.state_stream().layers()[0].weight);
  EXPECT_EQ(a.goal_stream().layers()[1].bias, b.goal_stream().layers()[1].bias);
  EXPECT_EQ(a.bias(), b.bias());
  o.seed = 2;  // another minibatch order
  UvfaModel c = small_model();
  train_bce(c, p.train, p.validation, o);
  EXPECT_NE(a.state_stream().layers()[0].weight, c.state_stream().layers()[0].weight);
}

TEST(Trainer, StopsEarlyAndKeepsTheBestParameters) {
  // 40 samples and a roomy model: it overfits, the validation loss turns up, patience runs out.
  const Problem p = make_problem();
  std::vector<Eigen::Index> few(40);
  std::iota(few.begin(), few.end(), Eigen::Index{0});
  const Dataset tiny = select_rows(p.train, few);
  UvfaModel model(
      UvfaShape{
          .state_dim = kStateDim, .goal_dim = kGoalDim, .state_hidden = {64, 64}, .goal_hidden = {64}, .embedding = 16},
      4);
  TrainOptions o;
  o.max_epochs = 2000;
  o.batch_size = 8;
  o.adam.learning_rate = 1e-2f;
  o.patience = 5;
  const TrainResult r = train_bce(model, tiny, p.validation, o);
  EXPECT_TRUE(r.stopped_early);
  ASSERT_LT(r.history.size(), 2000u);
  EXPECT_EQ(static_cast<int>(r.history.size()), r.best_epoch + o.patience);
  int best_flags = 0;
  for (const auto& e : r.history) best_flags += e.best;
  EXPECT_GE(best_flags, 1);
  EXPECT_TRUE(r.history[static_cast<std::size_t>(r.best_epoch) - 1].best);
  EXPECT_DOUBLE_EQ(evaluate(model, p.validation).bce, r.best_val_loss);
  EXPECT_LT(r.best_val_loss, r.history.back().val_loss);
}

TEST(Trainer, StopsWhenTheParametersAreNotFinite) {
  const Problem p = make_problem();
  UvfaModel model = small_model();
  model.state_stream().layers()[0].weight(0, 0) = NAN;
  const TrainResult r = train_bce(model, p.train, p.validation, quick_options());
  EXPECT_TRUE(r.stopped_early);
  EXPECT_EQ(r.history.size(), 1u);
  EXPECT_EQ(r.best_epoch, 0);
  EXPECT_TRUE(std::isinf(evaluate(model, p.validation).bce));
}

TEST(Trainer, RejectsMismatchedOrEmptyData) {
  const Problem p = make_problem();
  UvfaModel wrong(
      UvfaShape{
          .state_dim = kStateDim + 1, .goal_dim = kGoalDim, .state_hidden = {4}, .goal_hidden = {4}, .embedding = 2},
      1);
  EXPECT_THROW(train_bce(wrong, p.train, p.validation), std::invalid_argument);
  UvfaModel model = small_model();
  Dataset empty;
  empty.states.resize(0, kStateDim);
  empty.goals.resize(0, kGoalDim);
  EXPECT_THROW(train_bce(model, p.train, empty), std::invalid_argument);
}

TEST(Factorization, RecoversALowRankSuccessMatrix) {
  // Every state × goal observed once: success when goal size < state free space (rank 2 in
  // logit space, up to the sharpness of the step).
  SeededRandom rng(8);
  const Goals goals = make_goals(20, 0, rng);
  Dataset d;
  const int states = 150;
  d.states = Eigen::MatrixXf::Zero(states * 20, 1);
  d.goals = Eigen::MatrixXf::Zero(states * 20, 1);
  d.labels.resize(states * 20);
  d.durations = Eigen::VectorXf::Zero(states * 20);
  for (int s = 0; s < states; ++s) {
    const double free = rng.uniform();
    for (int g = 0; g < 20; ++g) {
      d.labels(s * 20 + g) = goals.features(g, 0) < free ? 1.0f : 0.0f;
      d.goal_ids.push_back(goals.ids[static_cast<std::size_t>(g)]);
      d.state_ids.push_back(7000 + s);
    }
  }
  const Factorization f = factor_value_matrix(d, 4);
  EXPECT_EQ(f.state_embeddings.rows(), states);
  EXPECT_EQ(f.goal_embeddings.rows(), 20);
  EXPECT_EQ(f.state_embeddings.cols(), 4);
  EXPECT_EQ(f.state_ids.front(), 7000);
  EXPECT_GT(f.train_auc, 0.98);
  EXPECT_LT(f.train_bce, 0.25);
  // The embeddings reproduce the entries they were fitted to.
  const float z = f.state_embeddings.row(0).dot(f.goal_embeddings.row(0)) + f.bias;
  EXPECT_EQ(z > 0, d.labels(0) > 0.5f);
}

TEST(TwoStage, FactorsRegressesAndFineTunes) {
  const Problem p = make_problem();
  UvfaModel model = small_model();
  TwoStageOptions o;
  o.regression = quick_options();
  o.fine_tuning = quick_options();
  std::vector<std::string> phases;
  o.regression.on_epoch = o.fine_tuning.on_epoch = [&](const EpochReport& r) { phases.emplace_back(r.phase); };
  const TwoStageResult r = train_two_stage(model, p.train, p.validation, o);
  EXPECT_GT(r.factorization.train_auc, 0.9);
  ASSERT_FALSE(r.regression.history.empty());
  ASSERT_TRUE(r.fine_tuning.has_value());
  EXPECT_EQ(phases.front(), "regression");
  EXPECT_EQ(phases.back(), "fine-tune");
  // Fine-tuning starts from the regressed model and keeps it unless it improves on it.
  EXPECT_LE(r.fine_tuning->best_val_loss, r.regression.best_val_loss);
  const Evaluation val = evaluate(model, p.validation);
  EXPECT_GT(val.auc, 0.95);
  EXPECT_GT(evaluate(model, p.unseen_goals).auc, 0.9);
  std::printf("[ two-stage] regression val AUC %.4f, after fine-tuning %.4f\n", r.regression.best_val_auc, val.auc);
}

}  // namespace
