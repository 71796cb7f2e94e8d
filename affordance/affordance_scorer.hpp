// V(s, g) for every skill at one state, the way the planner asks for it: goal embeddings
// computed once per skill, then at each state the state stream once per object the skills
// act on (plus once for skills on no object), in one batch, and a dot product per skill.
#pragma once

#include "affordance/features.hpp"
#include "affordance/uvfa_model.hpp"
#include "skills/skill_registry.hpp"

#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace saycan::affordance {

class AffordanceScorer {
 public:
  // `learned`: goal embeddings fitted for skills by text (learned_skill.hpp), used instead of
  // what their features give; one of another size is refused.
  AffordanceScorer(UvfaModel model, FeatureLayout layout, const skills::SkillRegistry& registry,
                   const std::map<std::string, Eigen::VectorXf>& learned = {});

  // One value per registry entry, in the registry's order.
  const Eigen::VectorXf& score(sim::Kitchen& kitchen);

  const UvfaModel& model() const { return model_; }
  const FeatureLayout& layout() const { return layout_; }

 private:
  UvfaModel model_;
  FeatureLayout layout_;
  std::vector<std::optional<std::string>> slots_;  // the objects (and none) the skills act on
  std::vector<int> slot_of_skill_;
  Eigen::MatrixXf goal_embeddings_;  // skills × k
  Eigen::MatrixXf state_inputs_;     // slots × state features
  Eigen::VectorXf values_;
};

}  // namespace saycan::affordance
