// Fitting a UvfaModel to rollouts, two ways, so a command can report which trains better:
//
// - train_bce: end to end, Adam on binary cross-entropy of σ(φ(s)·ψ(g) + b) against success.
// - train_two_stage: the recipe of Schaul et al. (2015, §3.1): (a) factor the observed
//   state × goal success matrix into low-rank embeddings, (b) regress φ and ψ onto them,
//   then optionally fine-tune end to end with train_bce.
//
// Both stop early on the validation loss and leave the model at its best epoch. The caller
// gives the validation split (split_by_state in dataset.hpp makes one that holds out whole
// start states; holding out goals measures generalisation to new skills).
#pragma once

#include "affordance/adam.hpp"
#include "affordance/dataset.hpp"
#include "affordance/uvfa_model.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace saycan::affordance {

struct EpochReport {
  std::string_view phase;  // "bce", "regression" or "fine-tune"
  int epoch = 0;           // from 1
  double train_loss = 0;   // mean over the epoch's minibatches: BCE, or MSE to the embeddings
  double val_loss = 0;     // always BCE of the whole model, so phases compare
  double val_auc = 0;
  bool best = false;  // the parameters the model will end with, so far
};
using EpochCallback = std::function<void(const EpochReport&)>;

struct TrainOptions {
  int max_epochs = 100;
  int batch_size = 256;
  AdamOptions adam{};
  int patience = 10;              // epochs without a validation improvement before stopping
  double min_improvement = 1e-4;  // what counts as one, in validation BCE
  std::uint64_t seed = 1;         // minibatch order
  EpochCallback on_epoch;         // may be empty
};

struct TrainResult {
  std::vector<EpochReport> history;
  int best_epoch = 0;  // 0: no epoch beat the starting parameters, which were kept
  double best_val_loss = 0;
  double best_val_auc = 0;
  bool stopped_early = false;
};

// Numerically stable BCE of a logit: max(z, 0) − z·y + log(1 + e^−|z|).
double bce_with_logits(float logit, float label);

struct Evaluation {
  double bce = 0;
  double auc = 0;
  double ece = 0;
  double brier = 0;
  Eigen::Index samples = 0;
};
Evaluation evaluate(const UvfaModel& model, const Dataset& data);

TrainResult train_bce(UvfaModel& model, const Dataset& train, const Dataset& validation,
                      const TrainOptions& options = {});

// --- The two-stage recipe.

struct FactorizationOptions {
  // Logistic matrix factorisation of the observed entries, full-batch Adam: every observed
  // (state, goal, success) contributes BCE(σ(u_s · v_g + c), y) + l2 · (|u_s|² + |v_g|²).
  // Logistic rather than least squares on the 0/1 entries, so that the embeddings' dot product
  // plus c is a logit, exactly what the two streams are regressed to produce.
  int iterations = 400;
  float learning_rate = 0.05f;
  float l2 = 1e-3f;  // per observation, so a state seen often is not shrunk more than one seen once
  std::uint64_t seed = 1;
};

struct Factorization {
  std::vector<std::int64_t> state_ids;  // row i of state_embeddings is state state_ids[i]
  Eigen::MatrixXf state_embeddings;     // distinct states × k
  std::vector<std::int32_t> goal_ids;   // row j of goal_embeddings is goal goal_ids[j]
  Eigen::MatrixXf goal_embeddings;      // distinct goals × k
  float bias = 0;
  double train_bce = 0;  // of σ(u·v + c) on the observed entries, after the last iteration
  double train_auc = 0;
};

// rank = the model's embedding size. Uses data.state_ids and data.goal_ids only, not features.
Factorization factor_value_matrix(const Dataset& data, int rank, const FactorizationOptions& options = {});

struct TwoStageOptions {
  FactorizationOptions factorization;
  TrainOptions regression;  // Adam on MSE to the embeddings; stops early on validation BCE
  bool fine_tune = true;
  TrainOptions fine_tuning;  // train_bce from the regressed streams
};

struct TwoStageResult {
  Factorization factorization;
  TrainResult regression;
  std::optional<TrainResult> fine_tuning;
};

TwoStageResult train_two_stage(UvfaModel& model, const Dataset& train, const Dataset& validation,
                               const TwoStageOptions& options = {});

}  // namespace saycan::affordance
