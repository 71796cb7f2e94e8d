#include "planner/score_table.hpp"

#include "planner/failure_memory.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace saycan::planner {

std::vector<ScoreRow> score_table(std::span<const std::string> skills, std::span<const double> lm,
                                  std::span<const double> affordance, Mode mode, const std::vector<bool>& excluded,
                                  const std::vector<int>& failures, const std::vector<bool>& refused) {
  if (lm.size() != skills.size() || affordance.size() != skills.size() ||
      (!excluded.empty() && excluded.size() != skills.size()) ||
      (!failures.empty() && failures.size() != skills.size()) ||
      (!refused.empty() && refused.size() != skills.size())) {
    throw std::invalid_argument(
        "score table: " + std::to_string(skills.size()) + " skills but " + std::to_string(lm.size()) + " LM scores, " +
        std::to_string(affordance.size()) + " affordances, " + std::to_string(excluded.size()) + " exclusions, " +
        std::to_string(failures.size()) + " failure counts and " + std::to_string(refused.size()) + " refusals");
  }
  std::vector<ScoreRow> rows(skills.size());
  for (std::size_t i = 0; i < skills.size(); ++i) {
    if (!std::isfinite(lm[i]) || !std::isfinite(affordance[i])) {
      throw std::invalid_argument("score table: '" + skills[i] + "' has LM score " + std::to_string(lm[i]) +
                                  " and affordance " + std::to_string(affordance[i]));
    }
    auto& r = rows[i];
    r.skill = skills[i];
    r.lm = lm[i];
    r.failures = failures.empty() ? 0 : failures[i];
    r.refused = !refused.empty() && refused[i];
    r.affordance = r.refused ? 0.0 : value_after_failures(affordance[i], r.failures);
    r.excluded = !excluded.empty() && excluded[i];
    switch (mode) {
      case Mode::saycan: r.combined = r.lm * r.affordance; break;
      case Mode::no_affordance: r.combined = r.lm; break;
      case Mode::affordance_only: r.combined = r.affordance; break;
    }
    if (r.excluded) r.combined = 0.0;
  }
  const auto ranked = by_rank(rows);
  for (std::size_t k = 0; k < ranked.size(); ++k)
    rows[static_cast<std::size_t>(ranked[k] - rows.data())].rank = static_cast<int>(k) + 1;
  return rows;
}

std::string failure_note(const ScoreRow& row) {
  if (row.failures == 0) return "";
  if (row.refused) return "refused here: ruled out";
  const std::string times = row.failures == 1   ? "once"
                            : row.failures == 2 ? "twice"
                                                : std::to_string(row.failures) + " times";
  return "failed here " + times + (row.failures >= kFailuresToRuleOut ? ": ruled out" : ": V halved");
}

std::vector<const ScoreRow*> by_rank(const std::vector<ScoreRow>& rows) {
  std::vector<const ScoreRow*> out(rows.size());
  std::iota(out.begin(), out.end(), rows.data());
  // Stable, so that equal scores keep the rows' (the registry's) order.
  std::stable_sort(out.begin(), out.end(),
                   [](const ScoreRow* a, const ScoreRow* b) { return a->combined > b->combined; });
  return out;
}

}  // namespace saycan::planner
