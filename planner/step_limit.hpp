// The most steps a run may take, wherever a step limit is given: the command line (run, eval,
// serve's default), a request to the service, saycan send. A run longer than this is looping,
// not planning.
#pragma once

namespace saycan::planner {

inline constexpr int kMaxStepLimit = 100;

}  // namespace saycan::planner
