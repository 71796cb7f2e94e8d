// The sweep that finds overlapping footprints agrees with testing every pair, on random
// rectangles dense enough that about half the sets overlap somewhere.
#include "sim/rectangle_overlap.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace saycan::sim;

namespace {

bool overlap(const Rectangle& a, const Rectangle& b) {
  return a.min.x() < b.max.x() && b.min.x() < a.max.x() && a.min.y() < b.max.y() && b.min.y() < a.max.y();
}

TEST(RectangleOverlap, AgreesWithEveryPairOnRandomSets) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> corner(0, 40), size(1, 6), count(1, 12);
  int with_overlap = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<Rectangle> rects;
    const int n = count(random);
    for (int i = 0; i < n; ++i) {
      // Whole numbers, so that edges meet exactly as often as they would not by chance.
      const Eigen::Vector2d min(corner(random), corner(random));
      rects.push_back({min, min + Eigen::Vector2d(size(random), size(random))});
    }
    bool any = false;
    for (std::size_t i = 0; i < rects.size(); ++i)
      for (std::size_t j = i + 1; j < rects.size(); ++j) any = any || overlap(rects[i], rects[j]);
    const auto found = find_overlap(rects);
    ASSERT_EQ(found.has_value(), any) << "trial " << trial;
    if (found) {
      EXPECT_LT(found->first, found->second);
      EXPECT_TRUE(overlap(rects[found->first], rects[found->second])) << "trial " << trial;
      ++with_overlap;
    }
  }
  EXPECT_GT(with_overlap, 500);
  EXPECT_LT(with_overlap, 2500);
}

TEST(RectangleOverlap, EdgesThatMeetAreNoOverlap) {
  const std::vector<Rectangle> grid = {{{0, 0}, {1, 1}}, {{1, 0}, {2, 1}}, {{0, 1}, {1, 2}}, {{1, 1}, {2, 2}}};
  EXPECT_FALSE(find_overlap(grid));
}

}  // namespace
