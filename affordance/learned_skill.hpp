// Learning a skill the value function was not trained on (a plugged-in one) from its own
// rollouts: its goal embedding is fitted with the state stream fixed, by logistic regression
// of its successes on the state embeddings, starting from (and pulled towards) the zero-shot
// embedding its features give. Learned embeddings travel in the model file's metadata, so a
// model and what was learned on top of it stay one checked file.
#pragma once

#include <Eigen/Core>

#include <map>
#include <string>

namespace saycan::affordance {

Eigen::VectorXf fit_goal_embedding(const Eigen::MatrixXf& state_embeddings, const Eigen::VectorXf& labels, float bias,
                                   const Eigen::VectorXf& initial, int iterations = 600, float learning_rate = 0.05f,
                                   float pull = 1e-3f);

// The learned embeddings in a model's metadata (JSON text), by skill text; none when the
// metadata holds none or is not JSON.
std::map<std::string, Eigen::VectorXf> learned_embeddings(const std::string& metadata);
// The metadata with `embedding` recorded for `text` (replacing an earlier one).
std::string with_learned_embedding(const std::string& metadata, const std::string& text,
                                   const Eigen::VectorXf& embedding);

}  // namespace saycan::affordance
