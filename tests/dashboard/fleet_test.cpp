#include "dashboard/fleet.hpp"

#include <gtest/gtest.h>

namespace saycan::dashboard {
namespace {

using service::RequestState;

const sim::Scene& kitchen() {
  static const sim::Scene scene = sim::Scene::load(std::string(SAYCAN_MODELS_DIR) + "/scenes/kitchen.json");
  return scene;
}

service::ScoreTable table(const std::string& request, const std::string& robot, int index, const std::string& chosen) {
  service::ScoreTable t{request, robot, planner::Mode::saycan, {}};
  t.step.index = index;
  t.step.chosen = chosen;
  t.step.ok = true;
  t.step.rows = {{chosen, 0.6, 1.0, 0.6, 1, false}, {"done", 0.4, 1.0, 0.4, 2, false}};
  return t;
}

service::World world(const std::string& robot, double x) {
  service::World w{robot, {}, {x, 0.0, 0.0}};
  w.state.objects["apple"] = "far counter";
  return w;
}

TEST(Fleet, ATableBecomesBarsAndTheWorldAKitchenWithThePath) {
  Fleet fleet(kitchen());
  fleet.on_skills({"a", {{"done", "done", "built-in"}}});
  fleet.on_world(world("a", 0.0));
  fleet.on_status({"r1", "a", RequestState::running, 0, "", "bring me an apple"});
  const auto events = fleet.on_score_table(table("r1", "a", 1, "find an apple"));
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].name, "table");
  const std::string html = events[0].data["html"];
  EXPECT_NE(html.find("<table class=\"scores\""), std::string::npos);
  EXPECT_NE(html.find("find an apple"), std::string::npos);
  EXPECT_NE(html.find("0.600"), std::string::npos);
  EXPECT_EQ(events[1].data["current"]["steps"][0]["skill"], "find an apple");
  EXPECT_EQ(events[1].data["state"], "running");

  const auto moved = fleet.on_world(world("a", 1.0));
  ASSERT_EQ(moved.size(), 1u);
  const std::string svg = moved[0].data["svg"];
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("apple (fruit, far counter)"), std::string::npos);
  EXPECT_NE(svg.find("the robot after step 1"), std::string::npos);
}

TEST(Fleet, AFinishedRequestOpensAsTheRunReport) {
  Fleet fleet(kitchen());
  fleet.on_world(world("a", 0.0));
  fleet.on_status({"r1", "a", RequestState::running, 0, "", "bring me an apple"});
  fleet.on_score_table(table("r1", "a", 1, "done"));
  EXPECT_EQ(fleet.report("nope"), std::nullopt);
  fleet.on_status({"r1", "a", RequestState::succeeded, 1, "done after 1 steps", "bring me an apple"});
  const auto page = fleet.report("r1");
  ASSERT_TRUE(page);
  EXPECT_NE(page->find("<!DOCTYPE html>"), std::string::npos);
  EXPECT_NE(page->find("ended: done"), std::string::npos);
  const auto robots = fleet.robots_json()["robots"];
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_EQ(robots[0]["state"], "idle");
  EXPECT_EQ(robots[0]["requests"][0]["report"], "/requests/r1/report");
}

TEST(Fleet, RobotsShowApartAndAGoneOneIsForgotten) {
  Fleet fleet(kitchen());
  fleet.on_skills({"a", {}});
  fleet.on_skills({"b", {}});
  fleet.on_status({"ra", "a", RequestState::accepted, 0, "", "x"});
  const auto robots = fleet.robots_json()["robots"];
  ASSERT_EQ(robots.size(), 2u);
  EXPECT_EQ(robots[0]["queue"], 1);
  EXPECT_EQ(robots[1]["queue"], 0);
  EXPECT_EQ(fleet.robot_of("ra"), "a");
  EXPECT_EQ(fleet.on_gone("a")[0].name, "gone");
  EXPECT_FALSE(fleet.has_robot("a"));
  EXPECT_EQ(fleet.robot_of("ra"), std::nullopt);
}

TEST(Fleet, KeepsABoundedHistoryAndRobotCount) {
  Fleet fleet(kitchen());
  for (int i = 0; i < 500; ++i) {
    const std::string id = std::to_string(i);
    fleet.on_status({id, "a", RequestState::running, 0, "", "x"});
    for (int k = 1; k <= 10; ++k) fleet.on_score_table(table(id, "a", k, "done"));
    fleet.on_status({id, "a", RequestState::succeeded, 10, "", "x"});
  }
  EXPECT_EQ(fleet.report("0"), std::nullopt);
  EXPECT_TRUE(fleet.report("499"));
  for (std::size_t i = 0; i < 2 * kMaxRobots; ++i) fleet.on_skills({std::to_string(i), {}});
  EXPECT_EQ(fleet.robots_json()["robots"].size(), kMaxRobots);
}

TEST(Fleet, AReportLinkHoldsTheRequestIdAsOnePathSegment) {
  Fleet fleet(kitchen());
  fleet.on_status({"a/b?c", "a", RequestState::succeeded, 0, "", "x"});
  EXPECT_EQ(fleet.robots_json()["robots"][0]["requests"][0]["report"], "/requests/a%2Fb%3Fc/report");
}

TEST(Fleet, ALastTableAfterTheFinalStatusIsStillShown) {
  Fleet fleet(kitchen());
  fleet.on_status({"r1", "a", RequestState::running, 0, "", "x"});
  fleet.on_status({"r1", "a", RequestState::succeeded, 1, "done after 1 steps", "x"});
  const auto events = fleet.on_score_table(table("r1", "a", 1, "done"));
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].name, "table");
  EXPECT_NE(fleet.report("r1")->find("Step 1: done"), std::string::npos);
}

TEST(Fleet, ALateCopyOfATableIsNotAStepAgain) {
  Fleet fleet(kitchen());
  fleet.on_status({"r1", "a", RequestState::running, 0, "", "x"});
  fleet.on_score_table(table("r1", "a", 1, "find an apple"));
  EXPECT_TRUE(fleet.on_score_table(table("r1", "a", 1, "find an apple")).empty());
  EXPECT_TRUE(fleet.on_score_table(table("r1", "a", 0, "find an apple")).empty());
  EXPECT_TRUE(fleet.on_score_table(table("r1", "a", 101, "find an apple")).empty());
}

}  // namespace
}  // namespace saycan::dashboard
