// A run as one self-contained HTML page, nothing loaded from elsewhere: the instruction and
// how it ended, a top-down drawing of the kitchen with the robot's path, a heat map of the
// combined scores of every skill over the steps, and each step's whole table.
#pragma once

#include "planner/kitchen_drawing.hpp"
#include "planner/run_result.hpp"
#include "sim/scene.hpp"

#include <string>

namespace saycan::planner {

// `start` is where the drawers and objects of `scene` stood as the run began: they are drawn
// there.
std::string run_html(const RunResult& run, const sim::Scene& scene, const KitchenLayout& start);

}  // namespace saycan::planner
