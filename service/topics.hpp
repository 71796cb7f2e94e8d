// The service's topics, each with its type and QoS in one place, for the service and every
// client (the table is in idl/saycan.idl):
//
//   rt/saycan/instruction   Instruction_   reliable, volatile, keep all
//   rt/saycan/cancel        Cancel_        reliable, volatile, keep all
//   rt/saycan/reload        Reload_        reliable, volatile, keep all (reload_topic)
//   rt/saycan/status        Status_        reliable, transient-local, keep last 1 per request
//   rt/saycan/score_table   ScoreTable_    reliable, transient-local, keep last 64 per robot
//   rt/saycan/skills        Skills_        reliable, transient-local, keep last 1 per robot
//   rt/saycan/world         World_         reliable, transient-local, keep last 1 per robot
//   rt/saycan/owner         Owner_         reliable, transient-local, keep last 1 per robot
//
// The names follow ROS 2's, but the types are keyed and so match no ROS 2 type: a ROS 2 node
// uses the robot's own topics, rt/<robot id>/saycan/... (service/ros2_mirror.hpp).
#pragma once

#include "idl/saycan.h"
#include "service/dds/participant.hpp"
#include "service/dds/qos.hpp"
#include "service/dds/topic.hpp"

namespace saycan::service {

// Writers and readers of commands: nothing is dropped, and nothing is kept for late joiners
// (a command is meant for the services running when it is sent).
dds::Qos command_qos();
// Transient-local state, the last `depth` samples per key kept for late joiners.
dds::Qos state_qos(int depth);

// History depths: a writer keeps what a late joiner should see; a status reader keeps more, so
// that a client that takes late still sees every transition of a request, not just the last.
inline constexpr int kStatusDepth = 1;
inline constexpr int kStatusReaderDepth = 32;
inline constexpr int kScoreTableDepth = 64;

struct Topics {
  explicit Topics(const dds::Participant& participant);

  dds::Topic<saycan_msg_dds__Instruction_> instruction;
  dds::Topic<saycan_msg_dds__Cancel_> cancel;
  dds::Topic<saycan_msg_dds__Status_> status;
  dds::Topic<saycan_msg_dds__ScoreTable_> score_table;
  dds::Topic<saycan_msg_dds__Skills_> skills;
  dds::Topic<saycan_msg_dds__World_> world;
  dds::Topic<saycan_msg_dds__Owner_> owner;
};

// Not one of Topics: a participant may create only the topics its permissions name, and those
// issued before reloads went over DDS do not name this one. Only the service and `saycan
// reload` create it.
inline constexpr const char* kReloadTopic = "rt/saycan/reload";
dds::Topic<saycan_msg_dds__Reload_> reload_topic(const dds::Participant& participant);

}  // namespace saycan::service
