// Every message through its topic and back, in one process: what the wire conversion writes is
// what it reads.
#include "service/wire.hpp"
#include "service/dds/reader.hpp"
#include "service/dds/writer.hpp"
#include "service/topics.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

namespace saycan::service {
namespace {

using namespace std::chrono_literals;

// Writes `message` on `topic` and returns what a reader in another participant takes.
template <class Sample, class Message>
auto round_trip(dds_domainid_t domain, dds::Topic<Sample> Topics::*topic, const Message& message, const dds::Qos& qos) {
  dds::Participant a(domain), b(domain);
  Topics ta(a), tb(b);
  dds::Writer<Sample> writer(a, ta.*topic, qos);
  dds::Reader<Sample> reader(b, tb.*topic, qos);
  std::vector<decltype(from_sample(std::declval<const Sample&>()))> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  write(writer, message);
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    reader.take([&](const Sample& s) { got.push_back(from_sample(s)); });
    std::this_thread::sleep_for(5ms);
  }
  if (got.size() != 1) throw std::runtime_error("expected one sample, took " + std::to_string(got.size()));
  return got.front();
}

TEST(Wire, InstructionsAndCancels) {
  const Instruction i{"9b7c1e2a-0c43-4a5e-9d2f-6c1b8e4f3a21", "kitchen", "bring me a snack ☕", "no-affordance", 7};
  const auto back = round_trip(64, &Topics::instruction, i, command_qos());
  EXPECT_EQ(back.request_id, i.request_id);
  EXPECT_EQ(back.robot_id, i.robot_id);
  EXPECT_EQ(back.text, i.text);
  EXPECT_EQ(back.mode, i.mode);
  EXPECT_EQ(back.step_limit, 7);
  const auto c = round_trip(64, &Topics::cancel, CancelRequest{"id-1", "kitchen"}, command_qos());
  EXPECT_EQ(c.request_id, "id-1");
  EXPECT_EQ(c.robot_id, "kitchen");
}

TEST(Wire, StatusesKeepTheirStateAndAnUnknownStateIsNoStatus) {
  for (const auto state : {RequestState::accepted, RequestState::running, RequestState::succeeded, RequestState::failed,
                           RequestState::rejected, RequestState::canceled}) {
    const Status s{"id", "kitchen", state, 3, "why", "bring me a snack"};
    const auto back = round_trip(65, &Topics::status, s, state_qos(kStatusDepth));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->state, state);
    EXPECT_EQ(back->step, 3);
    EXPECT_EQ(back->message, "why");
    EXPECT_EQ(back->instruction, "bring me a snack");
    EXPECT_EQ(parse_state(state_name(state)), state);
  }
  saycan_msg_dds__Status_ odd{};
  std::string id = "x", robot = "r", state = "PAUSED", empty;
  odd.request_id = id.data();
  odd.robot_id = robot.data();
  odd.state = state.data();
  odd.message = odd.instruction = empty.data();
  EXPECT_FALSE(from_sample(odd).has_value());
}

TEST(Wire, ScoreTablesCarryEveryRowInOrder) {
  ScoreTable t;
  t.request_id = "id";
  t.robot_id = "kitchen";
  t.mode = planner::Mode::affordance_only;
  t.step.index = 2;
  t.step.rows = {{"find an apple", 0.5, 0.9, 0.45, 2, false},
                 {"pick up the apple", 0.25, 0.8, 0.2, 3, true},
                 {"done", 0.75, 1.0, 0.75, 1, false}};
  t.step.chosen = "done";
  t.step.ok = false;
  t.step.reason = "it slipped";
  t.step.decision_ms = 12.5;
  t.step.duration_s = 3.25;
  const auto back = round_trip(66, &Topics::score_table, t, state_qos(kScoreTableDepth));
  EXPECT_EQ(back.mode, planner::Mode::affordance_only);
  EXPECT_EQ(back.step.index, 2);
  ASSERT_EQ(back.step.rows.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back.step.rows[k].skill, t.step.rows[k].skill);
    EXPECT_EQ(back.step.rows[k].lm, t.step.rows[k].lm);
    EXPECT_EQ(back.step.rows[k].affordance, t.step.rows[k].affordance);
    EXPECT_EQ(back.step.rows[k].combined, t.step.rows[k].combined);
    EXPECT_EQ(back.step.rows[k].rank, t.step.rows[k].rank);
    EXPECT_EQ(back.step.rows[k].excluded, t.step.rows[k].excluded);
  }
  EXPECT_EQ(back.step.chosen, "done");
  EXPECT_FALSE(back.step.ok);
  EXPECT_EQ(back.step.reason, "it slipped");
  EXPECT_EQ(back.step.decision_ms, 12.5);
  EXPECT_EQ(back.step.duration_s, 3.25);
}

TEST(Wire, SkillsAndWorlds) {
  const SkillList l{"kitchen",
                    {{"find an apple", "find", "built-in"}, {"wipe the table", "wipe", "plugins/wipe_table.so"}}};
  const auto skills = round_trip(67, &Topics::skills, l, state_qos(1));
  ASSERT_EQ(skills.skills.size(), 2u);
  EXPECT_EQ(skills.skills[1].text, "wipe the table");
  EXPECT_EQ(skills.skills[1].family, "wipe");
  EXPECT_EQ(skills.skills[1].origin, "plugins/wipe_table.so");

  World w;
  w.robot_id = "kitchen";
  w.state.robot_at = "table";
  w.state.objects = {{"apple", "gripper"}, {"coke can", "user"}};
  w.state.holding = "apple";
  w.state.drawers_open = {{"drawer", true}};
  w.base = {1.5, -2.0, 0.25};
  const auto back = round_trip(67, &Topics::world, w, state_qos(1));
  EXPECT_EQ(back.state, w.state);
  EXPECT_EQ(back.base.x, 1.5);
  EXPECT_EQ(back.base.y, -2.0);
  EXPECT_EQ(back.base.theta, 0.25);
  World between;
  between.robot_id = "kitchen";
  EXPECT_EQ(round_trip(67, &Topics::world, between, state_qos(1)).state, sim::SymbolicState{});
}

}  // namespace
}  // namespace saycan::service
