// What a caller may choose about one motion-planning query.
#pragma once

#include <cstdint>
#include <string>

namespace saycan::sim {

struct MotionOptions {
  std::string planner = "RRTConnect";  // see planner_names()
  double time_limit = 1.0;             // s for the planner; simplification is extra
  std::uint64_t seed = 1;              // the same seed and world give the same path
  bool simplify = true;                // shortcutting, then B-spline smoothing
  int ik_goals = 3;                    // pose goals: distinct collision-free IK solutions to aim at
};

}  // namespace saycan::sim
