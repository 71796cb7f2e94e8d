// Samples as the trainer consumes them: one row per attempted skill, in batch-major matrices.
// The goal and state ids say which rows share a goal or a start state; they are what the
// two-stage recipe factors over and what a leak-free validation split groups by.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace saycan::affordance {

struct Dataset {
  Eigen::MatrixXf states;     // n × state_dim
  Eigen::MatrixXf goals;      // n × goal_dim
  Eigen::VectorXf labels;     // n, 1 = the skill succeeded
  Eigen::VectorXf durations;  // n, simulated seconds
  std::vector<std::int32_t> goal_ids;
  std::vector<std::int64_t> state_ids;

  Eigen::Index size() const { return labels.size(); }
  int state_dim() const { return static_cast<int>(states.cols()); }
  int goal_dim() const { return static_cast<int>(goals.cols()); }

  // Throws std::invalid_argument naming the field whose row count disagrees.
  void check_consistent() const;
};

Dataset select_rows(const Dataset& data, std::span<const Eigen::Index> rows);

// Rows whose state id falls in a seeded random `fraction` of the distinct state ids go to
// the second set: samples from one start state never straddle the split, so validation
// measures new states, not memorised ones.
std::pair<Dataset, Dataset> split_by_state(const Dataset& data, double fraction, std::uint64_t seed);

}  // namespace saycan::affordance
