// Errors of the simulation layer. Loading a robot, a mesh or a scene throws SimError with a
// message that names the file and the element at fault; planning failures are not errors but
// results (see plan_result.hpp), because a caller is expected to act on them.
#pragma once

#include <stdexcept>
#include <string>

namespace saycan::sim {

class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace saycan::sim
