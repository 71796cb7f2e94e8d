// A step's score table as an HTML table of bars, p_LM, V and the combined score, each with
// its number beside it and the chosen skill marked: the report of `saycan run --html` and the
// dashboard's live view both show tables with it.
#pragma once

#include "planner/run_result.hpp"

#include <string>

namespace saycan::planner {

// The step's heading (its skill and outcome, times) and every row by rank.
std::string score_bars(const StepRecord& step);

// The style the tables (class "scores") need: bars in a colour-blind-safe blue.
extern const char* const kScoreBarsStyle;

}  // namespace saycan::planner
