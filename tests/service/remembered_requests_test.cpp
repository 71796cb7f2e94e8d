// The request ids a service remembers: at most its limit, the oldest forgotten first.
#include "service/remembered_requests.hpp"

#include <gtest/gtest.h>

#include <string>

namespace saycan::service {
namespace {

TEST(RememberedRequests, PastItsLimitTheOldestIsForgotten) {
  RememberedRequests seen(3);
  for (const char* id : {"a", "b", "c", "d"}) seen.remember(id, {RequestState::accepted, 0, std::nullopt});
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen.forgotten(), 1u);
  EXPECT_FALSE(seen.find("a"));
  for (const char* id : {"b", "c", "d"}) EXPECT_TRUE(seen.find(id)) << id;
}

TEST(RememberedRequests, AnUpdateKeepsItsPlaceInLine) {
  RememberedRequests seen(2);
  seen.remember("a", {RequestState::accepted, 0, std::nullopt});
  seen.remember("b", {RequestState::accepted, 0, std::nullopt});
  seen.remember("a", {RequestState::succeeded, 2, std::nullopt});
  ASSERT_TRUE(seen.find("a"));
  EXPECT_EQ(seen.find("a")->state, RequestState::succeeded);
  EXPECT_EQ(seen.find("a")->step, 2);
  seen.remember("c", {RequestState::accepted, 0, std::nullopt});
  EXPECT_FALSE(seen.find("a"));  // still the oldest: an update is no new request
  EXPECT_TRUE(seen.find("b"));
  EXPECT_TRUE(seen.find("c"));
}

TEST(RememberedRequests, ManyMoreIdsThanTheLimitHoldTheLimit) {
  RememberedRequests seen(1000);
  for (int i = 0; i < 100000; ++i) seen.remember("id-" + std::to_string(i), {RequestState::failed, 1, std::nullopt});
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_EQ(seen.forgotten(), 99000u);
  EXPECT_TRUE(seen.find("id-99999"));
  EXPECT_TRUE(seen.find("id-99000"));
  EXPECT_FALSE(seen.find("id-98999"));
}

}  // namespace
}  // namespace saycan::service
