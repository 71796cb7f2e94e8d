// The kitchen drawing's layout from what a service publishes of its world: the wire carries
// each object's place (a location, a drawer, the gripper), not its pose, so an object is
// drawn where the scene sets it when it is at its own place and in a row across the surface
// (or the drawer) it was moved to otherwise.
#pragma once

#include "planner/kitchen_drawing.hpp"
#include "sim/robot_state.hpp"
#include "sim/scene.hpp"
#include "sim/symbolic_state.hpp"

namespace saycan::dashboard {

// Objects and places the scene does not know (another scene's service) are left out.
planner::KitchenLayout world_layout(const sim::Scene& scene, const sim::SymbolicState& state,
                                    const sim::BasePose& base);

}  // namespace saycan::dashboard
