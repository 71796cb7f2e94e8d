// Two self-collision matrices compared pair by pair, for the tests of the ways a matrix is
// kept (the cache, the SRDF) that must give back what sampling gave.
#pragma once

#include "sim/self_collision_matrix.hpp"

#include <gtest/gtest.h>

namespace saycan::sim::test {

// The same pairs with the same reasons, and so the same pairs checked.
inline void expect_same_matrix(const SelfCollisionMatrix& a, const SelfCollisionMatrix& b) {
  ASSERT_EQ(a.link_count(), b.link_count());
  ASSERT_EQ(a.pairs().size(), b.pairs().size());
  for (std::size_t i = 0; i < a.pairs().size(); ++i) {
    EXPECT_EQ(a.pairs()[i].first, b.pairs()[i].first) << i;
    EXPECT_EQ(a.pairs()[i].second, b.pairs()[i].second) << i;
    EXPECT_EQ(a.pairs()[i].reason, b.pairs()[i].reason) << i;
  }
  for (int x = 0; x < a.link_count(); ++x)
    for (int y = 0; y < a.link_count(); ++y) EXPECT_EQ(a.enabled(x, y), b.enabled(x, y)) << x << " " << y;
}

}  // namespace saycan::sim::test
