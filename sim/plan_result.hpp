// The outcome of a motion-planning query. Failure is an ordinary result: its reason is
// written for a person to act on ("start in collision (link X with Y)").
#pragma once

#include <string>
#include <vector>

namespace saycan::sim {

enum class PlanStatus {
  Success,
  StartInCollision,
  GoalInCollision,
  GoalUnreachable,
  Timeout,
  InvalidPath,
  InvalidRequest
};

const char* to_string(PlanStatus status);

template <class Waypoint> struct Plan {
  PlanStatus status = PlanStatus::InvalidRequest;
  std::string reason;
  std::vector<Waypoint> waypoints;  // start first, goal last; checked densely
  double planning_seconds = 0.0;
  int states_checked = 0;  // validity checks spent on the query

  bool ok() const { return status == PlanStatus::Success; }
};

}  // namespace saycan::sim
