// A run as JSON (`saycan run --json`, the service's results):
//   {"instruction", "mode", "steps": [{"index", "skill", "ok", "reason", "decision_ms",
//    "duration_s", "base": [x, y, theta], "scores": [{"skill", "lm", "affordance", "combined",
//    "rank", "excluded", "failures"}...]}...], "done", "end", "message", "steps_failed",
//    "ended_after_failure", "final_state": {"robot_at", "holding", "drawer", "objects": {name: place}}}
// Scores are in the registry's order, as the step's table holds them; "affordance" is the V the
// choice used, lowered where "failures" (from this very state) is above 0.
#pragma once

#include "planner/run_result.hpp"

#include <nlohmann/json.hpp>

namespace saycan::planner {

nlohmann::json to_json(const ScoreRow& row);
nlohmann::json to_json(const StepRecord& step);
nlohmann::json to_json(const RunResult& run);

}  // namespace saycan::planner
