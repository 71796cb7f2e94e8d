// The service's ROS 2 topics: one robot's instructions and cancels read, and its statuses,
// score tables, skills, world and owner written, on rt/<robot id>/saycan/..., with the keyless
// types of idl/ros2/saycan_msgs.idl, beside the keyed topics a saycan client uses. What arrives
// here goes through the same checks and queue as what arrives on the keyed topics; what the
// service publishes goes out on both.
//
// QoS within what ROS 2's default profile (reliable, volatile, keep last 10) matches, from
// either side: readers reliable and volatile, so that a ROS 2 publisher's samples reach them;
// writers reliable and transient-local, keeping the last 10 (skills, world and owner their
// last one), which a volatile ROS 2 subscription matches and a transient-local one, like
// `ros2 topic echo`'s for a latched topic, is handed on joining.
//
// On a DDS Security domain these topics are in the default partition: their names hold the
// robot id, so a service's permissions name its robot's topics (service/security_documents.hpp).
#pragma once

#include "idl/saycan_msgs.h"
#include "service/dds/participant.hpp"
#include "service/dds/read_condition.hpp"
#include "service/dds/reader.hpp"
#include "service/dds/subscriber.hpp"
#include "service/dds/topic.hpp"
#include "service/dds/waitset.hpp"
#include "service/dds/writer.hpp"
#include "service/messages.hpp"
#include "service/wire.hpp"

#include <chrono>
#include <string>

namespace saycan::service {

// ROS 2's default history depth, rmw_qos_profile_default's.
inline constexpr int kRos2Depth = 10;

class Ros2Mirror {
 public:
  // `cancel_subscriber`: where the keyed cancels are read, whose partitions the cancels here are
  // read in too. robot_id must be a ROS 2 name token (service/ros2_names.hpp).
  Ros2Mirror(const dds::Participant& participant, const dds::Subscriber& cancel_subscriber,
             const std::string& robot_id);

  // Wakes `waitset` when an instruction or a cancel arrives.
  void attach(dds::WaitSet& waitset, dds_attach_t instruction_token, dds_attach_t cancel_token) const;

  // Takes what arrived: each(message, reader, info) for every instruction and every cancel.
  template <class OnInstruction, class OnCancel> void take(OnInstruction&& on_instruction, OnCancel&& on_cancel) const {
    instruction_reader_.take_with_info([&](const saycan_msgs_msg_dds__Instruction_& s, const dds_sample_info_t& info) {
      on_instruction(from_sample(s, robot_id_), instruction_reader_.handle(), info);
    });
    cancel_reader_.take_with_info([&](const saycan_msgs_msg_dds__Cancel_& s, const dds_sample_info_t& info) {
      on_cancel(from_sample(s, robot_id_), cancel_reader_.handle(), info);
    });
  }

  void publish(const Status& status) const { write(status_writer_, status); }
  void publish(const ScoreTable& table) const { write(score_table_writer_, table); }
  void publish(const SkillList& skills) const { write(skills_writer_, skills); }
  void publish(const World& world) const { write(world_writer_, world); }
  void publish(const Owner& owner) const { write(owner_writer_, owner); }
  // Waits until every matched reader acknowledged the statuses; false on timeout.
  bool wait_for_acks(std::chrono::nanoseconds timeout) const { return status_writer_.wait_for_acks(timeout); }

 private:
  std::string robot_id_;
  dds::Topic<saycan_msgs_msg_dds__Instruction_> instruction_;
  dds::Topic<saycan_msgs_msg_dds__Cancel_> cancel_;
  dds::Topic<saycan_msgs_msg_dds__Status_> status_;
  dds::Topic<saycan_msgs_msg_dds__ScoreTable_> score_table_;
  dds::Topic<saycan_msgs_msg_dds__Skills_> skills_;
  dds::Topic<saycan_msgs_msg_dds__World_> world_;
  dds::Topic<saycan_msgs_msg_dds__Owner_> owner_;
  dds::Reader<saycan_msgs_msg_dds__Instruction_> instruction_reader_;
  dds::Reader<saycan_msgs_msg_dds__Cancel_> cancel_reader_;
  dds::Writer<saycan_msgs_msg_dds__Status_> status_writer_;
  dds::Writer<saycan_msgs_msg_dds__ScoreTable_> score_table_writer_;
  dds::Writer<saycan_msgs_msg_dds__Skills_> skills_writer_;
  dds::Writer<saycan_msgs_msg_dds__World_> world_writer_;
  dds::Writer<saycan_msgs_msg_dds__Owner_> owner_writer_;
  dds::ReadCondition instruction_ready_, cancel_ready_;
};

}  // namespace saycan::service
