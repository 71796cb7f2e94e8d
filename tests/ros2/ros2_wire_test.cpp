// A ROS 2 node's side of the wire, without ROS 2: a participant with nothing but the types
// idlc generates from idl/ros2/saycan_msgs.idl (what rosidl makes of ros2/saycan_msgs), the
// topic names a node in namespace /ROBOT gets, and the QoS rmw_cyclonedds_cpp gives
// rmw_qos_profile_default (reliable, volatile, keep last 10, XCDR1), against a real
// `saycan serve`. It sends an instruction and hears its statuses, score tables and world to
// its end; has a bad one rejected; and cancels a running one.
//
//   ros2_wire_test SAYCAN MODEL DOMAIN
//
// Exit status 0 when every check held; otherwise what failed is on stderr.
#include "base/child_process.hpp"
#include "idl/saycan_msgs.h"

#include <dds/dds.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

int failures = 0;

void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
    ++failures;
  }
}

dds_entity_t checked(dds_entity_t entity, const char* what) {
  if (entity < 0) {
    std::fprintf(stderr, "%s: %s\n", what, dds_strretcode(entity));
    std::exit(2);
  }
  return entity;
}

// rmw_qos_profile_default as rmw_cyclonedds_cpp sets it on every reader and writer.
dds_qos_t* ros2_default_qos() {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_INFINITY);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

// The topics of a node in namespace /ROBOT: /ROBOT/saycan/NAME on the wire.
struct Node {
  Node(dds_domainid_t domain, const std::string& robot) {
    dds_qos_t* participant_qos = dds_create_qos();
    dds_qset_userdata(participant_qos, "enclave=/;", 10);  // what every ROS 2 participant announces
    participant = checked(dds_create_participant(domain, participant_qos, nullptr), "participant");
    dds_delete_qos(participant_qos);
    dds_qos_t* qos = ros2_default_qos();
    const auto topic = [&](const dds_topic_descriptor_t* desc, const char* name) {
      return checked(dds_create_topic(participant, desc, ("rt/" + robot + "/saycan/" + name).c_str(), nullptr, nullptr),
                     name);
    };
    instruction = checked(
        dds_create_writer(participant, topic(&saycan_msgs_msg_dds__Instruction__desc, "instruction"), qos, nullptr),
        "instruction writer");
    cancel = checked(dds_create_writer(participant, topic(&saycan_msgs_msg_dds__Cancel__desc, "cancel"), qos, nullptr),
                     "cancel writer");
    status = checked(dds_create_reader(participant, topic(&saycan_msgs_msg_dds__Status__desc, "status"), qos, nullptr),
                     "status reader");
    score_table = checked(
        dds_create_reader(participant, topic(&saycan_msgs_msg_dds__ScoreTable__desc, "score_table"), qos, nullptr),
        "score_table reader");
    world = checked(dds_create_reader(participant, topic(&saycan_msgs_msg_dds__World__desc, "world"), qos, nullptr),
                    "world reader");
    dds_delete_qos(qos);
  }
  ~Node() { dds_delete(participant); }

  bool matched() const {
    dds_publication_matched_status_t pub{};
    dds_subscription_matched_status_t sub{};
    for (const auto writer : {instruction, cancel}) {
      if (dds_get_publication_matched_status(writer, &pub) < 0 || pub.current_count == 0) return false;
    }
    for (const auto reader : {status, score_table, world}) {
      if (dds_get_subscription_matched_status(reader, &sub) < 0 || sub.current_count == 0) return false;
    }
    return true;
  }

  dds_entity_t participant, instruction, cancel, status, score_table, world;
};

struct Status {
  std::string state, message;
  int step;
};

// What the node heard, per request id.
struct Heard {
  std::map<std::string, std::vector<Status>> statuses;
  std::map<std::string, int> tables;  // whole score tables: rows, one of rank 1, the chosen skill named
  int worlds = 0;                     // with objects in places

  template <class Sample, class Each> static void take(dds_entity_t reader, Each&& each) {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    for (;;) {
      const int n = dds_take(reader, samples, infos, 16, 16);
      for (int i = 0; i < n; ++i) {
        if (infos[i].valid_data) each(*static_cast<const Sample*>(samples[i]));
      }
      if (n > 0) dds_return_loan(reader, samples, n);
      if (n < 16) return;
    }
  }

  void take_all(const Node& node) {
    take<saycan_msgs_msg_dds__Status_>(node.status, [&](const saycan_msgs_msg_dds__Status_& s) {
      statuses[s.request_id].push_back({s.state, s.message, s.step});
    });
    take<saycan_msgs_msg_dds__ScoreTable_>(node.score_table, [&](const saycan_msgs_msg_dds__ScoreTable_& t) {
      int first = 0;
      for (std::uint32_t i = 0; i < t.rows._length; ++i) first += t.rows._buffer[i].rank == 1 ? 1 : 0;
      if (t.rows._length > 0 && first == 1 && *t.chosen != '\0') ++tables[t.request_id];
    });
    take<saycan_msgs_msg_dds__World_>(node.world, [&](const saycan_msgs_msg_dds__World_& w) {
      if (w.objects._length > 0 && *w.objects._buffer[0].place != '\0') ++worlds;
    });
  }

  const Status* last(const std::string& id) const {
    const auto it = statuses.find(id);
    return it == statuses.end() || it->second.empty() ? nullptr : &it->second.back();
  }
  bool has(const std::string& id, const std::string& state) const {
    const auto it = statuses.find(id);
    if (it == statuses.end()) return false;
    for (const auto& s : it->second) {
      if (s.state == state) return true;
    }
    return false;
  }
};

bool is_final(const std::string& state) {
  return state == "SUCCEEDED" || state == "FAILED" || state == "REJECTED" || state == "CANCELED";
}

bool until(Heard& heard, const Node& node, std::chrono::seconds timeout, const std::function<bool()>& done) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    heard.take_all(node);
    if (done()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}

// Writes an instruction until the service answers it: a writer matched before the service's
// reader has matched it back may go unheard, and a resent request id still runs once.
bool send(Heard& heard, const Node& node, const char* id, const char* text, int step_limit) {
  saycan_msgs_msg_dds__Instruction_ s{};
  s.request_id = const_cast<char*>(id);
  s.text = const_cast<char*>(text);
  s.mode = const_cast<char*>("");
  s.step_limit = step_limit;
  for (int attempt = 0; attempt < 20; ++attempt) {
    checked(dds_write(node.instruction, &s), "write an instruction");
    if (until(heard, node, 1s, [&] { return heard.last(id) != nullptr; })) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: ros2_wire_test SAYCAN MODEL DOMAIN\n");
    return 2;
  }
  const std::string robot = "ros2_wire_" + std::to_string(::getpid());
  const std::string domain = argv[3];
  // Of the saycan code, only what starts the service as a child is used here.
  saycan::base::ChildProcess serve(
      {argv[1], "serve", "--domain", domain, "--robot-id", robot, "--model", argv[2], "--step-pause", "0.5"},
      saycan::base::ChildProcess::Stderr::inherited);

  {
    const Node node(static_cast<dds_domainid_t>(std::stoi(domain)), robot);
    Heard heard;
    const bool matched = until(heard, node, 60s, [&] { return node.matched(); });
    expect(matched, "the service's ROS 2 topics /" + robot + "/saycan/... matched a node of ROS 2's default QoS");
    if (matched) {
      expect(send(heard, node, "ros2-a", "bring me the apple", 3), "request ros2-a was answered");
      expect(until(heard, node, 60s,
                   [&] {
                     const auto* s = heard.last("ros2-a");
                     return s != nullptr && is_final(s->state);
                   }),
             "request ros2-a reached a final status");
      expect(heard.has("ros2-a", "ACCEPTED"), "request ros2-a was ACCEPTED");
      expect(heard.has("ros2-a", "RUNNING"), "request ros2-a was RUNNING");
      expect(heard.tables["ros2-a"] >= 1, "score tables of request ros2-a arrived");
      expect(heard.worlds >= 1, "the world arrived");

      expect(send(heard, node, "ros2-bad", "", 0), "request ros2-bad was answered");
      expect(until(heard, node, 10s, [&] { return heard.has("ros2-bad", "REJECTED"); }),
             "an empty instruction was REJECTED");
      if (const auto* s = heard.last("ros2-bad")) expect(!s->message.empty(), "the rejection says why");

      expect(send(heard, node, "ros2-b", "bring me the apple", 20), "request ros2-b was answered");
      expect(until(heard, node, 30s, [&] { return heard.tables["ros2-b"] >= 1; }), "request ros2-b ran a step");
      saycan_msgs_msg_dds__Cancel_ cancel{};
      cancel.request_id = const_cast<char*>("ros2-b");
      checked(dds_write(node.cancel, &cancel), "write a cancel");
      expect(until(heard, node, 30s,
                   [&] {
                     const auto* s = heard.last("ros2-b");
                     return s != nullptr && is_final(s->state);
                   }),
             "request ros2-b reached a final status");
      if (const auto* s = heard.last("ros2-b"))
        expect(s->state == "CANCELED", "request ros2-b was CANCELED, not " + s->state);
    }
  }

  serve.signal(SIGTERM);
  const int status = serve.reap(Clock::now() + 10s);
  expect(WIFEXITED(status) && WEXITSTATUS(status) == 0, "saycan serve exited cleanly");
  if (failures == 0)
    std::printf("a node of ROS 2's default QoS and types was served on /%s/saycan/...\n", robot.c_str());
  return failures == 0 ? 0 : 1;
}
