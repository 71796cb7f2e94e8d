// One step's table over every skill: the LM's relevance, the affordance (lowered where the skill
// already failed from this state, see failure_memory.hpp), what the mode combines them into,
// and the rank. The chosen skill is the one ranked 1; equal scores rank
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
  double affordance = 0.0;  // V(s, skill), lowered by `failures`, 0 when `refused`
  double combined = 0.0;    // p_LM × V, or one of them alone (Mode); 0 when excluded
  int rank = 0;             // 1 = chosen
  bool excluded = false;    // chosen too often in a row to be chosen again now
  int failures = 0;         // times it failed from this very state in this run, leaving it unchanged
  bool refused = false;     // one of those failures was a refusal: its precondition does not hold here
};

// "failed here once: V halved", "failed here twice: ruled out", "refused here: ruled out";
// "" when it has not failed here.
std::string failure_note(const ScoreRow& row);

// Rows in the order of `skills`; `affordance` is V as the value function predicts it, and a
// skill's V is lowered by its `failures` (value_after_failures), and is 0 where it `refused`.
// Throws std::invalid_argument when the spans differ in length, a score is not finite or a
// failure count negative.
std::vector<ScoreRow> score_table(std::span<const std::string> skills, std::span<const double> lm,
                                  std::span<const double> affordance, Mode mode, const std::vector<bool>& excluded = {},
                                  const std::vector<int>& failures = {}, const std::vector<bool>& refused = {});

// The rows from rank 1 down.
std::vector<const ScoreRow*> by_rank(const std::vector<ScoreRow>& rows);

}  // namespace saycan::planner
