#include "sim/drawer_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace saycan::sim {
namespace {

constexpr double kTouch = 1e-6;  // m: shapes closer than this to an edge stand on it

struct Box {
  Eigen::Vector3d min, max;
};

// The shape's axis-aligned bounds in the world: a mesh's from its bounding sphere.
Box bounds(const PlacedShape& placed) {
  Eigen::Vector3d half = half_extents(placed.shape);
  const auto kind = placed.shape.kind;
  if (kind == Shape::Kind::Box || kind == Shape::Kind::Cylinder) half = placed.origin.rotation().cwiseAbs() * half;
  const Eigen::Vector3d centre = placed.origin.translation();
  return {centre - half, centre + half};
}

bool overlaps(double lo, double hi, double min, double max) { return lo < max - kTouch && hi > min + kTouch; }

}  // namespace

DrawerClearance drawer_clearance(const Drawer& drawer, const std::vector<Furniture>& furniture) {
  const int along = std::abs(drawer.axis.y()) >= std::abs(drawer.axis.x()) ? 1 : 0;
  const int side = 1 - along;
  const double pull = drawer.axis[along] < 0 ? -1.0 : 1.0;
  const Surface& in = drawer.interior;
  const double front = pull < 0 ? in.min[along] : in.max[along];
  constexpr double inf = std::numeric_limits<double>::infinity();
  DrawerClearance out{inf, -inf};

  for (const auto& placed : drawer.shapes) {
    const Box b = bounds(placed);
    if (b.max.z() <= in.height + kTouch) continue;  // the floor and what lies under it
    const bool beside_span = overlaps(b.min[along], b.max[along], in.min[along], in.max[along]);
    const bool across_span = overlaps(b.min[side], b.max[side], in.min[side], in.max[side]);
    if (beside_span && b.max[side] <= in.min[side] + kTouch)
      out.wall_gap = std::min(out.wall_gap, in.min[side] - b.max[side]);
    if (beside_span && b.min[side] >= in.max[side] - kTouch)
      out.wall_gap = std::min(out.wall_gap, b.min[side] - in.max[side]);
    const double inner = pull < 0 ? b.max[along] : b.min[along];
    if (across_span && (inner - front) * pull >= -kTouch) out.wall_gap = std::min(out.wall_gap, (inner - front) * pull);
  }
  for (const auto& piece : furniture) {
    for (const auto& placed : piece.shapes) {
      const Box b = bounds(placed);
      if (b.min.z() <= in.height + kTouch) continue;  // beside or under the floor, not over it
      if (!overlaps(b.min[side], b.max[side], in.min[side], in.max[side]) ||
          !overlaps(b.min[along], b.max[along], in.min[along], in.max[along])) {
        continue;
      }
      out.covered = std::max(out.covered, ((pull < 0 ? b.min[along] : b.max[along]) - front) * pull);
    }
  }
  return out;
}

}  // namespace saycan::sim
