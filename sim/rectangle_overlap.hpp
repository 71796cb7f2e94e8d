// Whether any two of many axis-aligned rectangles overlap, as the objects standing on one
// surface must not: a sweep along x in O(n log n), so that a scene of a million objects is
// checked as quickly as it is read (every pair, as before, took 20 s for 20,000 objects).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace saycan::sim {

struct Rectangle {
  Eigen::Vector2d min;
  Eigen::Vector2d max;  // greater than min on both axes
};

// Two rectangles (first < second in `rectangles`) whose interiors overlap, or none; touching
// edges are no overlap.
std::optional<std::pair<std::size_t, std::size_t>> find_overlap(const std::vector<Rectangle>& rectangles);

}  // namespace saycan::sim
