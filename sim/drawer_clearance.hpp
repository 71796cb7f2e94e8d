// How much room a drawer leaves a hand that reaches into it from above, read from its walls and
// from the furniture over it: a scene's own drawer may stand in a counter of any depth.
#pragma once

#include "sim/scene.hpp"

#include <vector>

namespace saycan::sim {

// A hand may reach past the closed floor's edge by `wall_gap` before it meets a wall of the
// drawer beside or before the floor (infinite when no wall stands there). The furniture above
// the floor begins `covered` before the closed floor's front edge, against the pull (negative
// when it begins behind the edge, minus infinity when nothing covers the floor): opening the
// drawer by `travel` brings out a strip `travel - covered` deep.
DrawerClearance drawer_clearance(const Drawer& drawer, const std::vector<Furniture>& furniture);

}  // namespace saycan::sim
