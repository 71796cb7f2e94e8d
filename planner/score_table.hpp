// One step's table over every skill: the LM's relevance, the affordance, what the mode
// combines them into, and the rank. The chosen skill is the one ranked 1; equal scores rank
// in the registry's order, so the same inputs always choose the same skill.
#pragma once

#include "planner/mode.hpp"

#include <span>
#include <string>
#include <vector>

namespace saycan::planner {

struct ScoreRow {
  std::string skill;
  double lm = 0.0;          // p_LM(skill | prompt), over the candidates
  double affordance = 0.0;  // V(s, skill)
  double combined = 0.0;    // p_LM × V, or one of them alone (Mode); 0 when excluded
  int rank = 0;             // 1 = chosen
  bool excluded = false;    // chosen too often in a row to be chosen again now
};

// Rows in the order of `skills`. Throws std::invalid_argument when the spans differ in length
// or a score is not finite.
std::vector<ScoreRow> score_table(std::span<const std::string> skills, std::span<const double> lm, std::span<const double> affordance,
                                  Mode mode, const std::vector<bool>& excluded = {});

// The rows from rank 1 down.
std::vector<const ScoreRow*> by_rank(const std::vector<ScoreRow>& rows);

}  // namespace saycan::planner
