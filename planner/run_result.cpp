#include "planner/run_result.hpp"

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

}  // namespace saycan::planner
