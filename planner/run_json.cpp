#include "planner/run_json.hpp"

namespace saycan::planner {

nlohmann::json to_json(const ScoreRow& row) {
  return {{"skill", row.skill},       {"lm", row.lm},          {"affordance", row.affordance},
          {"combined", row.combined}, {"rank", row.rank},      {"excluded", row.excluded},
          {"failures", row.failures}, {"refused", row.refused}};
}

nlohmann::json to_json(const StepRecord& step) {
  nlohmann::json scores = nlohmann::json::array();
  for (const auto& row : step.rows) scores.push_back(to_json(row));
  return {{"index", step.index},
          {"skill", step.chosen},
          {"ok", step.ok},
          {"reason", step.reason},
          {"decision_ms", step.decision_ms},
          {"duration_s", step.duration_s},
          {"base", {step.base.x, step.base.y, step.base.theta}},
          {"scores", std::move(scores)}};
}

nlohmann::json to_json(const RunResult& run) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& step : run.steps) steps.push_back(to_json(step));
  nlohmann::json corrections = nlohmann::json::array();
  for (const auto& c : run.corrections) corrections.push_back({{"typed", c.typed}, {"read", c.read}});
  return {{"instruction", run.instruction},
          {"corrections", std::move(corrections)},
          {"mode", mode_name(run.mode)},
          {"steps", std::move(steps)},
          {"done", run.end == RunEnd::done},
          {"end", end_name(run.end)},
          {"message", run.message},
          {"steps_failed", failed_step_count(run)},
          {"ended_after_failure", failed_step_before_end(run) != nullptr},
          {"final_state", run.final_state.to_json()}};
}

}  // namespace saycan::planner
