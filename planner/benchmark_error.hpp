// Errors in an instruction benchmark: a file that cannot be read, a line that is not a valid
// instruction, a predicate naming what the scene does not have, an initial state the kitchen
// cannot be set to. The message leads with "FILE:LINE: " and names the field at fault.
#pragma once

#include <stdexcept>

namespace saycan::planner {

class BenchmarkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace saycan::planner
