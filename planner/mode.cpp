#include "planner/mode.hpp"

#include <stdexcept>

namespace saycan::planner {

std::string mode_name(Mode mode) {
  switch (mode) {
    case Mode::saycan: return "saycan";
    case Mode::no_affordance: return "no-affordance";
    case Mode::affordance_only: return "affordance-only";
  }
  throw std::invalid_argument("unknown planner mode " + std::to_string(static_cast<int>(mode)));
}

Mode parse_mode(std::string_view name) {
  for (const Mode m : {Mode::saycan, Mode::no_affordance, Mode::affordance_only}) {
    if (name == mode_name(m)) return m;
  }
  throw std::invalid_argument("unknown mode '" + std::string(name) +
                              "' (expected saycan, no-affordance or affordance-only)");
}

}  // namespace saycan::planner
