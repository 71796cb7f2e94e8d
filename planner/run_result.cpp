#include "planner/run_result.hpp"

#include <algorithm>

namespace saycan::planner {

std::string end_name(RunEnd end) {
  switch (end) {
    case RunEnd::done: return "done";
    case RunEnd::step_limit: return "step limit";
    case RunEnd::canceled: return "canceled";
    case RunEnd::infeasible: return "infeasible";
    case RunEnd::refused: return "refused";
  }
  return "unknown";
}

int failed_step_count(const RunResult& run) {
  return static_cast<int>(std::count_if(run.steps.begin(), run.steps.end(), [](const StepRecord& s) { return !s.ok; }));
}

const StepRecord* failed_step_before_end(const RunResult& run) {
  const std::size_t before_end = run.end == RunEnd::done ? 2 : 1;
  if (run.steps.size() < before_end) return nullptr;
  const StepRecord& step = run.steps[run.steps.size() - before_end];
  return step.ok ? nullptr : &step;
}

}  // namespace saycan::planner
