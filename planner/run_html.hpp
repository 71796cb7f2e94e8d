// A run as one self-contained HTML page, nothing loaded from elsewhere: the instruction and
// how it ended, a top-down drawing of the kitchen with the robot's path, a heat map of the
// combined scores of every skill over the steps, and each step's whole table.
#pragma once

#include "planner/run_result.hpp"
#include "sim/kitchen.hpp"

#include <string>

namespace saycan::planner {

// `start` is the kitchen as the run began (a copy taken before it): its furniture, drawers
// and objects are drawn where they stood.
std::string run_html(const RunResult& run, sim::Kitchen& start);

}  // namespace saycan::planner
