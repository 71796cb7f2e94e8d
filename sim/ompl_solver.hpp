// The OMPL plumbing the arm and the base planners share: a state space with our validity
// check and our dense motion check, a planner by name, seeded sampling, simplification, and
// a final dense validation of the path before anyone sees it.
#pragma once

#include "sim/motion_options.hpp"
#include "sim/plan_result.hpp"

#include <ompl/base/StateSpace.h>

#include <functional>
#include <vector>

namespace saycan::sim {

struct OmplProblem {
  ompl::base::StateSpacePtr space;
  std::function<bool(const ompl::base::State*)> valid;
  // How many straight segments the step a -> b must be checked in (see motion_bound.hpp).
  std::function<int(const ompl::base::State*, const ompl::base::State*)> segments;
};

// Plans from `start` to any of `goals` (all already known to be valid). The waypoints are the
// space's reals (copyToReals) of each state of the accepted path. The accepted path is checked
// densely once more, against `final_check` when given (the exact shapes, where `problem`
// searched on approximations of them), else against `problem`.
Plan<std::vector<double>> solve_ompl(const OmplProblem& problem, const std::vector<double>& start,
                                     const std::vector<std::vector<double>>& goals, const MotionOptions& options,
                                     const OmplProblem* final_check = nullptr);

// Checks a given path (of the space's reals) the same way: -1 when it is valid, else the index
// of the first waypoint that is invalid or cannot be reached densely from the one before.
int check_path_dense(const OmplProblem& problem, const std::vector<std::vector<double>>& path);

}  // namespace saycan::sim
