// What a run of the planner leaves: every step's score table and outcome, how it ended, and
// the state it ended in.
#pragma once

#include "planner/mode.hpp"
#include "planner/score_table.hpp"
#include "planner/spelling.hpp"
#include "sim/robot_state.hpp"
#include "sim/symbolic_state.hpp"

#include <string>
#include <vector>

namespace saycan::planner {

struct StepRecord {
  int index = 0;               // 1, 2, ...
  std::vector<ScoreRow> rows;  // every skill, in the registry's order
  std::string chosen;
  bool ok = false;
  std::string reason;        // why it failed
  double decision_ms = 0.0;  // wall time of the LM and affordance scoring and the choice
  double duration_s = 0.0;   // simulated time the skill took
  sim::BasePose base;        // where the base stood after it
};

enum class RunEnd { done, step_limit, canceled, infeasible, refused };

// "done", "step limit", "canceled", "infeasible", "refused"
std::string end_name(RunEnd end);

struct RunResult {
  std::string instruction;              // as the prompt wrote it, typing errors mended
  std::vector<Correction> corrections;  // the words mended, as typed and as read
  Mode mode = Mode::saycan;
  std::vector<StepRecord> steps;
  RunEnd end = RunEnd::done;
  std::string message;  // how it ended, for a person (the best candidates when infeasible)
  sim::SymbolicState final_state;
  sim::BasePose start;  // where the base stood before the first step
};

// How many of the run's steps failed.
int failed_step_count(const RunResult& run);

// The failed step the run ended right after (the one before "done" when it chose it, its
// last step otherwise), or null when it did not end right after a failure.
const StepRecord* failed_step_before_end(const RunResult& run);

}  // namespace saycan::planner
