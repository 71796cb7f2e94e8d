// The MLP's backward pass against central finite differences of its forward pass, and the
// single-sample path against the batch path.
#include "affordance/mlp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace {

using namespace saycan::affordance;

// L = Σ c ⊙ MLP(X): dL/dOutput = c, so any gradient can be checked against differences of L.
double loss(const Mlp& mlp, const Eigen::MatrixXf& x, const Eigen::MatrixXf& c) {
  return static_cast<double>((mlp.forward(x).array() * c.array()).sum());
}

// Central differences in float need a step large enough to beat rounding, small enough not
// to cross a ReLU kink; relative tolerance with an absolute floor covers both.
void expect_close(double analytic, double numeric, const std::string& what) {
  EXPECT_NEAR(analytic, numeric, 2e-2 * std::max(1.0, std::abs(numeric))) << what;
}

// The smallest |pre-activation| of any hidden unit over the batch: a difference quotient
// across a ReLU kink measures the kink, not the gradient.
float kink_margin(const Mlp& mlp, const Eigen::MatrixXf& x) {
  float margin = INFINITY;
  Eigen::MatrixXf a = x;
  for (std::size_t l = 0; l + 1 < mlp.layers().size(); ++l) {
    Eigen::MatrixXf pre = a * mlp.layers()[l].weight.transpose();
    pre.rowwise() += mlp.layers()[l].bias.transpose();
    margin = std::min(margin, pre.cwiseAbs().minCoeff());
    a = pre.cwiseMax(0.0f);
  }
  return margin;
}

TEST(Mlp, GradientsMatchFiniteDifferences) {
  Mlp mlp({5, 7, 6, 3}, 42);
  Eigen::MatrixXf x;
  // Non-zero biases, so the bias gradients are exercised away from the initial point too; and a
  // draw whose hidden units all sit well clear of their kinks for steps of h.
  for (unsigned seed = 1;; ++seed) {
    std::srand(seed);
    for (auto& l : mlp.layers()) l.bias.setRandom();
    x = Eigen::MatrixXf::Random(4, 5);
    if (kink_margin(mlp, x) > 0.03f) break;
    ASSERT_LT(seed, 1000u);
  }
  const Eigen::MatrixXf c = Eigen::MatrixXf::Random(4, 3);

  MlpActivations acts;
  mlp.forward(x, acts);
  MlpGradients grads;
  Eigen::MatrixXf dx;
  mlp.backward(acts, c, grads, &dx);
  ASSERT_EQ(grads.layers.size(), 3u);

  const float h = 1e-3f;
  Eigen::MatrixXf xp = x;
  // The loss's slope along one weight, bias or input by central differences; `v` ends as it began.
  const auto slope = [&](float& v) {
    const float saved = v;
    v = saved + h;
    const double up = loss(mlp, xp, c);
    v = saved - h;
    const double down = loss(mlp, xp, c);
    v = saved;
    return (up - down) / (2 * h);
  };
  for (std::size_t l = 0; l < mlp.layers().size(); ++l) {
    auto& layer = mlp.layers()[l];
    for (Eigen::Index i = 0; i < layer.weight.size(); ++i) {
      expect_close(grads.layers[l].weight.data()[i], slope(layer.weight.data()[i]),
                   "weight " + std::to_string(i) + " of layer " + std::to_string(l));
    }
    for (Eigen::Index i = 0; i < layer.bias.size(); ++i) {
      expect_close(grads.layers[l].bias(i), slope(layer.bias(i)),
                   "bias " + std::to_string(i) + " of layer " + std::to_string(l));
    }
  }
  for (Eigen::Index i = 0; i < x.size(); ++i)
    expect_close(dx.data()[i], slope(xp.data()[i]), "input " + std::to_string(i));
}

TEST(Mlp, BackwardOverwritesGradients) {
  Mlp mlp({3, 4, 2}, 1);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(5, 3);
  const Eigen::MatrixXf c = Eigen::MatrixXf::Random(5, 2);
  MlpActivations acts;
  mlp.forward(x, acts);
  MlpGradients once, twice;
  mlp.backward(acts, c, once);
  mlp.backward(acts, c, twice);
  mlp.backward(acts, c, twice);
  for (std::size_t l = 0; l < once.layers.size(); ++l) {
    EXPECT_EQ(once.layers[l].weight, twice.layers[l].weight);
    EXPECT_EQ(once.layers[l].bias, twice.layers[l].bias);
  }
}

TEST(Mlp, SingleSamplePathEqualsBatchPath) {
  Mlp mlp({6, 16, 9, 4}, 9);
  for (auto& l : mlp.layers()) l.bias.setRandom();
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(3, 6);
  const Eigen::MatrixXf batch = mlp.forward(x);
  std::vector<float> scratch(2 * static_cast<std::size_t>(mlp.widest_layer()));
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const Eigen::VectorXf row = x.row(r).transpose();
    Eigen::VectorXf out(4);
    mlp.forward_one(row.data(), out.data(), scratch.data());
    EXPECT_TRUE(out.isApprox(batch.row(r).transpose(), 1e-5f)) << out.transpose() << " vs " << batch.row(r);
  }
}

TEST(Mlp, HeInitialisationIsSeededAndScaled) {
  const Mlp a({200, 300, 1}, 5), b({200, 300, 1}, 5), c({200, 300, 1}, 6);
  EXPECT_EQ(a.layers()[0].weight, b.layers()[0].weight);
  EXPECT_NE(a.layers()[0].weight, c.layers()[0].weight);
  const auto& w = a.layers()[0].weight;
  const double mean = w.mean();
  const double var = (w.array() - mean).square().mean();
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(var, 2.0 / 200.0, 0.1 * 2.0 / 200.0);
  EXPECT_TRUE(a.layers()[0].bias.isZero());
  EXPECT_EQ(a.parameter_count(), 200u * 300 + 300 + 300 + 1);
}

TEST(Mlp, RejectsLayersThatDoNotChain) {
  std::vector<DenseLayer> layers{{Eigen::MatrixXf::Zero(4, 3), Eigen::VectorXf::Zero(4)},
                                 {Eigen::MatrixXf::Zero(2, 5), Eigen::VectorXf::Zero(2)}};
  EXPECT_THROW(Mlp{layers}, std::invalid_argument);
  EXPECT_THROW(Mlp({3}, 1), std::invalid_argument);
  EXPECT_THROW(Mlp({3, 0, 1}, 1), std::invalid_argument);
  Mlp ok({3, 2}, 1);
  EXPECT_THROW(ok.forward(Eigen::MatrixXf::Zero(2, 4)), std::invalid_argument);
}

}  // namespace
