// The RAII layer over the Cyclone DDS C API, on the service's own topics and QoS, in one
// process over the loopback domain of service/dds/loopback.xml (each test on its own domain).
#include "idl/saycan.h"
#include "service/dds/guard_condition.hpp"
#include "service/dds/read_condition.hpp"
#include "service/dds/reader.hpp"
#include "service/dds/waitset.hpp"
#include "service/dds/writer.hpp"
#include "service/topics.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace saycan::service {
namespace {

using namespace std::chrono_literals;

// Polls `done` until it holds or two seconds pass.
template <class Done> bool eventually(Done&& done) {
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

char* c_str(const std::string& s) { return const_cast<char*>(s.c_str()); }

TEST(DdsLayer, CommandsArriveInOrderWithNothingDropped) {
  dds::Participant service(60), client(60);
  Topics service_topics(service), client_topics(client);
  dds::Reader<saycan_msg_dds__Instruction_> reader(service, service_topics.instruction, command_qos());
  dds::Writer<saycan_msg_dds__Instruction_> writer(client, client_topics.instruction, command_qos());
  ASSERT_TRUE(eventually([&] { return writer.matched_readers() == 1; }));

  // One key (the robot), many samples: keep-all keeps every one.
  const std::string robot = "r1", text = "bring me a snack", mode;
  for (int i = 0; i < 200; ++i) {
    const std::string id = "req-" + std::to_string(i);
    saycan_msg_dds__Instruction_ s{c_str(id), c_str(robot), c_str(text), c_str(mode), i};
    writer.write(s);
  }
  std::vector<int> got;
  ASSERT_TRUE(eventually([&] {
    reader.take([&](const saycan_msg_dds__Instruction_& s) {
      EXPECT_EQ(std::string(s.request_id), "req-" + std::to_string(s.step_limit));
      got.push_back(s.step_limit);
    });
    return got.size() == 200;
  }));
  for (int i = 0; i < 200; ++i) EXPECT_EQ(got[static_cast<std::size_t>(i)], i);
}

TEST(DdsLayer, LateJoinerGetsTheLastSixtyFourScoreTables) {
  dds::Participant service(61);
  Topics service_topics(service);
  dds::Writer<saycan_msg_dds__ScoreTable_> writer(service, service_topics.score_table, state_qos(kScoreTableDepth));
  const std::string id = "req", robot = "r1", mode = "saycan", chosen = "done", reason, skill = "done";
  saycan_msg_dds__ScoreRow_ row{c_str(skill), 0.5, 1.0, 0.5, 1, false};
  for (int step = 1; step <= 70; ++step) {
    saycan_msg_dds__ScoreTable_ s{};
    s.request_id = c_str(id);
    s.robot_id = c_str(robot);
    s.step = step;
    s.mode = c_str(mode);
    s.rows = {1, 1, &row, false};
    s.chosen = c_str(chosen);
    s.reason = c_str(reason);
    writer.write(s);
  }

  dds::Participant late(61);
  Topics late_topics(late);
  dds::Reader<saycan_msg_dds__ScoreTable_> reader(late, late_topics.score_table, state_qos(kScoreTableDepth));
  std::vector<int> steps;
  EXPECT_TRUE(eventually([&] {
    reader.take([&](const saycan_msg_dds__ScoreTable_& s) {
      steps.push_back(s.step);
      ASSERT_EQ(s.rows._length, 1u);
      EXPECT_STREQ(s.rows._buffer[0].skill, "done");
    });
    return steps.size() >= 64;
  }));
  ASSERT_EQ(steps.size(), 64u);
  EXPECT_EQ(steps.front(), 7);
  EXPECT_EQ(steps.back(), 70);
}

TEST(DdsLayer, AReaderHearsWhenAnInstanceLosesItsWriter) {
  dds::Participant client(62);
  Topics client_topics(client);
  dds::Reader<saycan_msg_dds__Skills_> reader(client, client_topics.skills, state_qos(1));
  std::optional<dds::Participant> service(std::in_place, 62);
  {
    Topics service_topics(*service);
    dds::Writer<saycan_msg_dds__Skills_> writer(*service, service_topics.skills, state_qos(1));
    const std::string robot = "kitchen-2", text = "done", family = "done", origin = "built-in";
    saycan_msg_dds__Skill_ skill{c_str(text), c_str(family), c_str(origin)};
    saycan_msg_dds__Skills_ s{c_str(robot), {1, 1, &skill, false}};
    writer.write(s);
    std::string seen;
    ASSERT_TRUE(eventually([&] {
      reader.take([&](const saycan_msg_dds__Skills_& k) { seen = k.robot_id; });
      return !seen.empty();
    }));
    EXPECT_EQ(seen, "kitchen-2");
  }
  service.reset();
  std::string gone;
  EXPECT_TRUE(eventually([&] {
    reader.take([](const saycan_msg_dds__Skills_&) { ADD_FAILURE() << "no new data was written"; },
                [&](const saycan_msg_dds__Skills_& k) { gone = k.robot_id; });
    return !gone.empty();
  }));
  EXPECT_EQ(gone, "kitchen-2");
}

TEST(DdsLayer, AWaitsetWakesOnDataAndOnItsGuardCondition) {
  dds::Participant participant(63);
  Topics topics(participant);
  dds::Reader<saycan_msg_dds__Cancel_> reader(participant, topics.cancel, command_qos());
  dds::Writer<saycan_msg_dds__Cancel_> writer(participant, topics.cancel, command_qos());
  dds::ReadCondition ready(reader);
  dds::GuardCondition stop(participant);
  dds::WaitSet waitset(participant);
  waitset.attach(ready, 1);
  waitset.attach(stop, 2);

  EXPECT_TRUE(waitset.wait(10ms).empty());
  std::thread stopper([&] { stop.trigger(); });
  EXPECT_EQ(waitset.wait(5s), std::vector<dds_attach_t>{2});
  stopper.join();
  EXPECT_TRUE(stop.take());
  EXPECT_FALSE(stop.take());

  const std::string id = "a", robot = "r";
  saycan_msg_dds__Cancel_ c{c_str(id), c_str(robot)};
  writer.write(c);
  EXPECT_EQ(waitset.wait(5s), std::vector<dds_attach_t>{1});
  EXPECT_EQ(reader.take([](const saycan_msg_dds__Cancel_&) {}), 1u);
  EXPECT_TRUE(waitset.wait(10ms).empty());
}

TEST(DdsLayer, FailuresNameTheCall) {
  try {
    dds::Participant participant(100000);
    FAIL() << "a domain id beyond DDS's range was accepted";
  } catch (const dds::DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot join DDS domain 100000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace saycan::service
