#include "affordance/trainer.hpp"

#include "affordance/metrics.hpp"
#include "affordance/seeded_random.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace saycan::affordance {

namespace {

std::span<const float> as_span(const Eigen::VectorXf& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

void check_data(const UvfaModel& model, const Dataset& data, const char* which) {
  data.check_consistent();
  if (data.state_dim() != model.state_dim() || data.goal_dim() != model.goal_dim())
    throw std::invalid_argument(std::string(which) + " data has " + std::to_string(data.state_dim()) + " state and " +
                                std::to_string(data.goal_dim()) + " goal features, the model " +
                                std::to_string(model.state_dim()) + " and " + std::to_string(model.goal_dim()));
}

void check_inputs(const UvfaModel& model, const Dataset& train, const Dataset& validation, const TrainOptions& o) {
  check_data(model, train, "training");
  check_data(model, validation, "validation");
  if (train.size() == 0) throw std::invalid_argument("no training samples");
  // Early stopping and "keep the best" have nothing to go on without it.
  if (validation.size() == 0) throw std::invalid_argument("no validation samples");
  if (o.batch_size < 1) throw std::invalid_argument("batch size " + std::to_string(o.batch_size));
}

void gather_rows(const Eigen::MatrixXf& m, std::span<const Eigen::Index> rows, Eigen::MatrixXf& out) {
  out.resize(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    for (std::size_t i = 0; i < rows.size(); ++i) out(static_cast<Eigen::Index>(i), c) = m(rows[i], c);
}

// Keeps the parameters of the best validation loss seen, starting from the initial ones, and
// says when patience has run out.
class BestKeeper {
 public:
  BestKeeper(const UvfaModel& start, const Evaluation& e) : best_(start), loss_(e.bce), auc_(e.auc) {}

  bool offer(const UvfaModel& model, int epoch, const Evaluation& e, const TrainOptions& o) {
    if (e.bce < loss_ - o.min_improvement) {
      best_ = model;
      loss_ = e.bce;
      auc_ = e.auc;
      epoch_ = epoch;
      since_ = 0;
      return true;
    }
    ++since_;
    return false;
  }
  bool out_of_patience(const TrainOptions& o) const { return since_ >= o.patience; }

  void finish(UvfaModel& model, TrainResult& r) const {
    model = best_;
    r.best_epoch = epoch_;
    r.best_val_loss = loss_;
    r.best_val_auc = auc_;
  }

 private:
  UvfaModel best_;
  double loss_, auc_;
  int epoch_ = 0, since_ = 0;
};

// Runs the epoch loop common to both kinds of training: shuffles, calls `step` per
// minibatch (it returns the batch's summed loss), validates, reports, stops early.
template <class Step>
TrainResult run_epochs(UvfaModel& model, const Dataset& train, const Dataset& validation, const TrainOptions& o,
                       std::string_view phase, Step&& step) {
  TrainResult result;
  BestKeeper keeper(model, evaluate(model, validation));
  SeededRandom rng(o.seed);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(train.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  for (int epoch = 1; epoch <= o.max_epochs; ++epoch) {
    rng.shuffle(order);
    double loss_sum = 0;
    for (std::size_t start = 0; start < order.size(); start += static_cast<std::size_t>(o.batch_size)) {
      const std::size_t m = std::min(order.size() - start, static_cast<std::size_t>(o.batch_size));
      loss_sum += step(std::span<const Eigen::Index>(order).subspan(start, m));
    }
    const Evaluation e = evaluate(model, validation);
    EpochReport report{phase, epoch, loss_sum / static_cast<double>(order.size()), e.bce, e.auc, false};
    report.best = keeper.offer(model, epoch, e, o);
    result.history.push_back(report);
    if (o.on_epoch) o.on_epoch(report);
    // Non-finite loss: the parameters are NaN or overflowing and will not recover.
    if ((keeper.out_of_patience(o) || !std::isfinite(report.train_loss)) && epoch < o.max_epochs) {
      result.stopped_early = true;
      break;
    }
  }
  keeper.finish(model, result);
  return result;
}

TrainResult train_bce_phase(UvfaModel& model, const Dataset& train, const Dataset& validation, const TrainOptions& o,
                            std::string_view phase) {
  check_inputs(model, train, validation, o);
  Adam adam(model.parameters(), o.adam);
  Eigen::MatrixXf s, g, d_phi, d_psi;
  Eigen::VectorXf z, dz;
  MlpActivations acts_s, acts_g;
  MlpGradients grad_s, grad_g;
  float grad_b = 0;
  return run_epochs(model, train, validation, o, phase, [&](std::span<const Eigen::Index> rows) {
    gather_rows(train.states, rows, s);
    gather_rows(train.goals, rows, g);
    const Eigen::MatrixXf& phi = model.state_stream().forward(s, acts_s);  // m × k
    const Eigen::MatrixXf& psi = model.goal_stream().forward(g, acts_g);   // m × k
    z = (phi.array() * psi.array()).rowwise().sum().matrix();
    z.array() += model.bias();
    const auto m = static_cast<Eigen::Index>(rows.size());
    dz.resize(m);
    double loss = 0;
    for (Eigen::Index i = 0; i < m; ++i) {
      const float y = train.labels(rows[static_cast<std::size_t>(i)]);
      loss += bce_with_logits(z(i), y);
      dz(i) = (sigmoid(z(i)) - y) / static_cast<float>(m);  // d mean BCE / dz
    }
    // z = Σ_j φ_j ψ_j + b, so dz/dφ = ψ, dz/dψ = φ, dz/db = 1.
    d_phi = (psi.array().colwise() * dz.array()).matrix();
    d_psi = (phi.array().colwise() * dz.array()).matrix();
    grad_b = dz.sum();
    model.state_stream().backward(acts_s, d_phi, grad_s);
    model.goal_stream().backward(acts_g, d_psi, grad_g);
    auto blocks = grad_s.blocks();
    const auto goal_blocks = grad_g.blocks();
    blocks.insert(blocks.end(), goal_blocks.begin(), goal_blocks.end());
    blocks.push_back({&grad_b, 1, false});
    adam.step(blocks);
    return loss;
  });
}

// Distinct ids in order of first appearance, and each sample's index into them.
template <class Id> std::pair<std::vector<Id>, std::vector<Eigen::Index>> index_ids(const std::vector<Id>& ids) {
  std::unordered_map<Id, Eigen::Index> index;
  std::vector<Id> distinct;
  std::vector<Eigen::Index> of_sample;
  of_sample.reserve(ids.size());
  for (const Id& id : ids) {
    auto [it, inserted] = index.try_emplace(id, static_cast<Eigen::Index>(distinct.size()));
    if (inserted) distinct.push_back(id);
    of_sample.push_back(it->second);
  }
  return {std::move(distinct), std::move(of_sample)};
}

}  // namespace

double bce_with_logits(float logit, float label) {
  const double z = logit, y = label;
  return std::max(z, 0.0) - z * y + std::log1p(std::exp(-std::abs(z)));
}

Evaluation evaluate(const UvfaModel& model, const Dataset& data) {
  check_data(model, data, "evaluation");
  Evaluation e;
  e.samples = data.size();
  if (data.size() == 0) return e;
  const Eigen::VectorXf z = model.logits(data.states, data.goals);
  if (!z.allFinite()) {
    // Diverged parameters: no epoch like this is ever the best, and the metrics are undefined.
    e.bce = std::numeric_limits<double>::infinity();
    e.auc = e.ece = e.brier = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  Eigen::VectorXf p(z.size());
  double loss = 0;
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    loss += bce_with_logits(z(i), data.labels(i));
    p(i) = sigmoid(z(i));
  }
  e.bce = loss / static_cast<double>(z.size());
  // On the logits: the same ranking as the probabilities, without ties where σ saturates.
  e.auc = roc_auc(as_span(z), as_span(data.labels));
  e.ece = expected_calibration_error(as_span(p), as_span(data.labels));
  e.brier = brier_score(as_span(p), as_span(data.labels));
  return e;
}

TrainResult train_bce(UvfaModel& model, const Dataset& train, const Dataset& validation, const TrainOptions& o) {
  return train_bce_phase(model, train, validation, o, "bce");
}

Factorization factor_value_matrix(const Dataset& data, int rank, const FactorizationOptions& o) {
  data.check_consistent();
  if (rank < 1) throw std::invalid_argument("factorisation rank " + std::to_string(rank));
  if (data.size() == 0) throw std::invalid_argument("no samples to factor");
  auto [state_ids, state_of] = index_ids(data.state_ids);
  auto [goal_ids, goal_of] = index_ids(data.goal_ids);

  // One column per state or goal (k × n): each observation touches two contiguous columns.
  SeededRandom rng(o.seed);
  Eigen::MatrixXf u(rank, static_cast<Eigen::Index>(state_ids.size()));
  Eigen::MatrixXf v(rank, static_cast<Eigen::Index>(goal_ids.size()));
  for (Eigen::Index i = 0; i < u.size(); ++i) u.data()[i] = static_cast<float>(0.1 * rng.normal());
  for (Eigen::Index i = 0; i < v.size(); ++i) v.data()[i] = static_cast<float>(0.1 * rng.normal());
  // Start the offset at the base rate's logit, so the embeddings only model the deviations.
  const double rate = std::clamp(static_cast<double>(data.labels.mean()), 1e-3, 1.0 - 1e-3);
  float c = static_cast<float>(std::log(rate / (1.0 - rate)));

  AdamOptions adam_options;
  adam_options.learning_rate = o.learning_rate;
  Adam adam({{u.data(), static_cast<std::size_t>(u.size()), false},
             {v.data(), static_cast<std::size_t>(v.size()), false},
             {&c, 1, false}},
            adam_options);
  Eigen::MatrixXf gu(u.rows(), u.cols()), gv(v.rows(), v.cols());
  float gc = 0;
  const auto n = static_cast<float>(data.size());
  Eigen::VectorXf z(data.size());
  for (int it = 0; it <= o.iterations; ++it) {
    gu.setZero();
    gv.setZero();
    gc = 0;
    const int k = rank;
    const float decay = 2.0f * o.l2 / n;
    // Plain loops over the two k-columns each observation touches: this is the whole cost of
    // the factorisation, and expression templates per column cost more than the arithmetic.
    for (Eigen::Index i = 0; i < data.size(); ++i) {
      const float* us = u.col(state_of[static_cast<std::size_t>(i)]).data();
      const float* vg = v.col(goal_of[static_cast<std::size_t>(i)]).data();
      float dot = 0;
      for (int j = 0; j < k; ++j) dot += us[j] * vg[j];
      z(i) = dot + c;
      if (it == o.iterations) continue;  // the last pass only scores
      const float e = (sigmoid(z(i)) - data.labels(i)) / n;
      float* gus = gu.col(state_of[static_cast<std::size_t>(i)]).data();
      float* gvg = gv.col(goal_of[static_cast<std::size_t>(i)]).data();
      for (int j = 0; j < k; ++j) {
        gus[j] += e * vg[j] + decay * us[j];
        gvg[j] += e * us[j] + decay * vg[j];
      }
      gc += e;
    }
    if (it == o.iterations) break;
    adam.step({{gu.data(), static_cast<std::size_t>(gu.size()), false},
               {gv.data(), static_cast<std::size_t>(gv.size()), false},
               {&gc, 1, false}});
  }

  Factorization f;
  f.state_ids = std::move(state_ids);
  f.goal_ids = std::move(goal_ids);
  f.state_embeddings = u.transpose();
  f.goal_embeddings = v.transpose();
  f.bias = c;
  double loss = 0;
  for (Eigen::Index i = 0; i < z.size(); ++i) loss += bce_with_logits(z(i), data.labels(i));
  f.train_bce = loss / static_cast<double>(z.size());
  f.train_auc = roc_auc(as_span(z), as_span(data.labels));
  return f;
}

TwoStageResult train_two_stage(UvfaModel& model, const Dataset& train, const Dataset& validation,
                               const TwoStageOptions& o) {
  check_inputs(model, train, validation, o.regression);
  TwoStageResult result;
  result.factorization = factor_value_matrix(train, model.embedding_size(), o.factorization);
  const Factorization& f = result.factorization;

  // Each training sample's regression targets: its state's and its goal's embedding.
  std::unordered_map<std::int64_t, Eigen::Index> state_row;
  std::unordered_map<std::int32_t, Eigen::Index> goal_row;
  for (std::size_t i = 0; i < f.state_ids.size(); ++i) state_row[f.state_ids[i]] = static_cast<Eigen::Index>(i);
  for (std::size_t i = 0; i < f.goal_ids.size(); ++i) goal_row[f.goal_ids[i]] = static_cast<Eigen::Index>(i);
  std::vector<Eigen::Index> state_target(static_cast<std::size_t>(train.size())), goal_target(state_target.size());
  for (std::size_t i = 0; i < state_target.size(); ++i) {
    state_target[i] = state_row.at(train.state_ids[i]);
    goal_target[i] = goal_row.at(train.goal_ids[i]);
  }

  // The offset is the factorisation's; only the streams learn in this stage.
  model.bias() = f.bias;
  std::vector<ParameterBlock> params = model.state_stream().parameters();
  const auto goal_params = model.goal_stream().parameters();
  params.insert(params.end(), goal_params.begin(), goal_params.end());
  Adam adam(params, o.regression.adam);
  Eigen::MatrixXf s, g, ts, tg, d_phi, d_psi;
  std::vector<Eigen::Index> ts_rows, tg_rows;
  MlpActivations acts_s, acts_g;
  MlpGradients grad_s, grad_g;
  const float k = static_cast<float>(model.embedding_size());
  result.regression =
      run_epochs(model, train, validation, o.regression, "regression", [&](std::span<const Eigen::Index> rows) {
        gather_rows(train.states, rows, s);
        gather_rows(train.goals, rows, g);
        ts_rows.clear();
        tg_rows.clear();
        for (auto r : rows) {
          ts_rows.push_back(state_target[static_cast<std::size_t>(r)]);
          tg_rows.push_back(goal_target[static_cast<std::size_t>(r)]);
        }
        gather_rows(f.state_embeddings, ts_rows, ts);
        gather_rows(f.goal_embeddings, tg_rows, tg);
        const auto m = static_cast<float>(rows.size());
        // Loss per sample: mean squared error over the k coordinates, of each stream, summed.
        d_phi = model.state_stream().forward(s, acts_s) - ts;  // m × k
        d_psi = model.goal_stream().forward(g, acts_g) - tg;
        const double loss = (d_phi.squaredNorm() + d_psi.squaredNorm()) / k;
        d_phi *= 2.0f / (m * k);
        d_psi *= 2.0f / (m * k);
        model.state_stream().backward(acts_s, d_phi, grad_s);
        model.goal_stream().backward(acts_g, d_psi, grad_g);
        auto blocks = grad_s.blocks();
        const auto goal_blocks = grad_g.blocks();
        blocks.insert(blocks.end(), goal_blocks.begin(), goal_blocks.end());
        adam.step(blocks);
        return loss;
      });

  if (o.fine_tune) result.fine_tuning = train_bce_phase(model, train, validation, o.fine_tuning, "fine-tune");
  return result;
}

}  // namespace saycan::affordance
