#include "affordance/learned_skill.hpp"

#include "sim/json_reader.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace saycan::affordance {
namespace {
constexpr const char* kKey = "learned_goal_embeddings";
}

Eigen::VectorXf fit_goal_embedding(const Eigen::MatrixXf& state_embeddings, const Eigen::VectorXf& labels, float bias,
                                   const Eigen::VectorXf& initial, int iterations, float learning_rate, float pull) {
  // Full-batch Adam on the mean logistic loss; the pull keeps a skill with few rollouts near
  // what its features already said.
  Eigen::VectorXf psi = initial, m = Eigen::VectorXf::Zero(initial.size()), v = Eigen::VectorXf::Zero(initial.size());
  const float n = static_cast<float>(std::max<Eigen::Index>(1, labels.size()));
  for (int t = 1; t <= iterations; ++t) {
    const Eigen::VectorXf logits = (state_embeddings * psi).array() + bias;        // [n]
    const Eigen::VectorXf p = (1.0f / (1.0f + (-logits.array()).exp())).matrix();  // [n]
    const Eigen::VectorXf grad = state_embeddings.transpose() * (p - labels) / n + pull * (psi - initial);
    m = 0.9f * m + 0.1f * grad;
    v = 0.999f * v + 0.001f * grad.cwiseProduct(grad);
    const float c1 = 1.0f - std::pow(0.9f, static_cast<float>(t));
    const float c2 = 1.0f - std::pow(0.999f, static_cast<float>(t));
    psi -= (learning_rate * (m / c1).array() / ((v / c2).array().sqrt() + 1e-8f)).matrix();
  }
  return psi;
}

std::map<std::string, Eigen::VectorXf> learned_embeddings(const std::string& metadata) {
  std::map<std::string, Eigen::VectorXf> out;
  const auto json = sim::try_parse_json(metadata);
  if (!json || !json->is_object() || !json->contains(kKey) || !(*json)[kKey].is_object()) return out;
  for (const auto& [text, values] : (*json)[kKey].items()) {
    if (!values.is_array()) continue;
    Eigen::VectorXf e(static_cast<Eigen::Index>(values.size()));
    bool finite = true;
    for (std::size_t i = 0; i < values.size(); ++i) {
      finite = finite && values[i].is_number() && std::isfinite(values[i].get<double>());
      e[static_cast<Eigen::Index>(i)] = finite ? values[i].get<float>() : 0.0f;
    }
    if (finite) out[text] = e;
  }
  return out;
}

std::string with_learned_embedding(const std::string& metadata, const std::string& text,
                                   const Eigen::VectorXf& embedding) {
  // Within the depth limit: dump() recurses through what it writes.
  auto json = sim::try_parse_json(metadata).value_or(nlohmann::json::object());
  if (!json.is_object()) json = nlohmann::json::object();
  json[kKey][text] = std::vector<float>(embedding.data(), embedding.data() + embedding.size());
  return json.dump();
}

}  // namespace saycan::affordance
