#include "dashboard/event_stream.hpp"

#include <gtest/gtest.h>

namespace saycan::dashboard {
namespace {

using namespace std::chrono_literals;

TEST(EventStream, EventsAreOneLineOfData) {
  EXPECT_EQ(sse_event("table", {{"text", "a\nb"}}), "event: table\ndata: {\"text\":\"a\\nb\"}\n\n");
}

TEST(EventStream, EverySubscriberGetsTheStateThenEachEventInOrder) {
  EventStream stream(2, 1000);
  auto a = stream.subscribe("first\n\n");
  stream.publish("one\n\n");
  auto b = stream.subscribe("");
  stream.publish("two\n\n");
  EXPECT_EQ(a->next(1s), "first\n\none\n\ntwo\n\n");
  EXPECT_EQ(b->next(1s), "two\n\n");
  EXPECT_EQ(b->next(10ms), ": keep-alive\n\n");
}

TEST(EventStream, BoundsSubscribersAndDropsOnesThatFallBehind) {
  EventStream stream(2, 100);
  auto a = stream.subscribe("");
  auto b = stream.subscribe("");
  EXPECT_EQ(stream.subscribe(""), nullptr);
  stream.publish(std::string(60, 'x'));
  EXPECT_EQ(a->next(1s)->size(), 60u);
  stream.publish(std::string(60, 'y'));  // b has not read: 120 bytes would be queued
  EXPECT_TRUE(b->closed());
  EXPECT_EQ(b->next(1s), std::nullopt);
  EXPECT_EQ(stream.subscribers(), 1u);
  EXPECT_NE(stream.subscribe(""), nullptr);  // its place is free again
  stream.close();
  EXPECT_EQ(a->next(1s), std::nullopt);
}

}  // namespace
}  // namespace saycan::dashboard
