// Which numbers pick the skill: SayCan's product of relevance and affordance, or one of the
// two alone, for the ablations of SayCan's tables.
#pragma once

#include <string>
#include <string_view>

namespace saycan::planner {

enum class Mode { saycan, no_affordance, affordance_only };

// "saycan", "no-affordance", "affordance-only": the names the command line takes.
std::string mode_name(Mode mode);
// Throws std::invalid_argument naming the value and the known modes.
Mode parse_mode(std::string_view name);

}  // namespace saycan::planner
