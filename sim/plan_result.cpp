#include "sim/plan_result.hpp"

namespace saycan::sim {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success: return "success";
    case PlanStatus::StartInCollision: return "start in collision";
    case PlanStatus::GoalInCollision: return "goal in collision";
    case PlanStatus::GoalUnreachable: return "goal unreachable";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::InvalidPath: return "invalid path";
    case PlanStatus::InvalidRequest: return "invalid request";
  }
  return "?";
}

}  // namespace saycan::sim
