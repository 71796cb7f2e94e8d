#include "affordance/affordance_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace saycan::affordance {

AffordanceScorer::AffordanceScorer(UvfaModel model, FeatureLayout layout, const skills::SkillRegistry& registry,
                                   const std::map<std::string, Eigen::VectorXf>& learned)
    : model_(std::move(model)), layout_(std::move(layout)) {
  if (model_.state_dim() != layout_.state_size() || model_.goal_dim() != layout_.goal_size()) {
    throw std::invalid_argument("the affordance model reads " + std::to_string(model_.state_dim()) + " state and " +
                                std::to_string(model_.goal_dim()) + " goal features; this scene has " +
                                std::to_string(layout_.state_size()) + " and " + std::to_string(layout_.goal_size()));
  }
  const auto& entries = registry.entries();
  goal_embeddings_.resize(static_cast<Eigen::Index>(entries.size()), model_.embedding_size());
  Eigen::VectorXf psi;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& goal = entries[i].skill->goal();
    const auto features = layout_.goal(goal);
    model_.embed_goal(features.data(), psi);
    if (auto it = learned.find(entries[i].skill->text()); it != learned.end()) {
      if (it->second.size() != psi.size())
        throw std::invalid_argument("the learned embedding of '" + it->first + "' has the wrong size");
      psi = it->second;
    }
    goal_embeddings_.row(static_cast<Eigen::Index>(i)) = psi.transpose();
    const auto object = FeatureLayout::object_of(goal);
    auto it = std::find(slots_.begin(), slots_.end(), object);
    if (it == slots_.end()) it = slots_.insert(slots_.end(), object);
    slot_of_skill_.push_back(static_cast<int>(it - slots_.begin()));
  }
  state_inputs_.resize(static_cast<Eigen::Index>(slots_.size()), layout_.state_size());
  values_.resize(static_cast<Eigen::Index>(entries.size()));
}

const Eigen::VectorXf& AffordanceScorer::score(sim::Kitchen& kitchen) {
  layout_.states(kitchen, slots_, state_inputs_);
  // [slots × state] -> [slots × k]: one batched pass of the state stream.
  const Eigen::MatrixXf phi = model_.state_stream().forward(state_inputs_);
  for (Eigen::Index i = 0; i < values_.size(); ++i) {
    const float logit =
        phi.row(slot_of_skill_[static_cast<std::size_t>(i)]).dot(goal_embeddings_.row(i)) + model_.bias();
    values_[i] = 1.0f / (1.0f + std::exp(-logit));
  }
  return values_;
}

}  // namespace saycan::affordance
