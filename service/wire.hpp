// Conversions between the service's messages (service/messages.hpp) and the C samples of
// idl/saycan.h, and of idl/saycan_msgs.h for its ROS 2 topics, whose robot is in the topic's
// name, not in the sample. A sample written is built on the stack around the message's own strings (DDS
// copies it during the write); a sample received is copied out of DDS's loan.
#pragma once

#include "idl/saycan.h"
#include "idl/saycan_msgs.h"
#include "service/dds/writer.hpp"
#include "service/messages.hpp"

#include <optional>

namespace saycan::service {

void write(const dds::Writer<saycan_msg_dds__Instruction_>& writer, const Instruction& message);
void write(const dds::Writer<saycan_msg_dds__Cancel_>& writer, const CancelRequest& message);
void write(const dds::Writer<saycan_msg_dds__Reload_>& writer, const ReloadRequest& message);
void write(const dds::Writer<saycan_msg_dds__Status_>& writer, const Status& message);
void write(const dds::Writer<saycan_msg_dds__ScoreTable_>& writer, const ScoreTable& message);
void write(const dds::Writer<saycan_msg_dds__Skills_>& writer, const SkillList& message);
void write(const dds::Writer<saycan_msg_dds__World_>& writer, const World& message);
void write(const dds::Writer<saycan_msg_dds__Owner_>& writer, const Owner& message);

void write(const dds::Writer<saycan_msgs_msg_dds__Status_>& writer, const Status& message);
void write(const dds::Writer<saycan_msgs_msg_dds__ScoreTable_>& writer, const ScoreTable& message);
void write(const dds::Writer<saycan_msgs_msg_dds__Skills_>& writer, const SkillList& message);
void write(const dds::Writer<saycan_msgs_msg_dds__World_>& writer, const World& message);
void write(const dds::Writer<saycan_msgs_msg_dds__Owner_>& writer, const Owner& message);

// Drops the request's status from what late joiners are handed.
void unregister(const dds::Writer<saycan_msg_dds__Status_>& writer, const Status& message);

Instruction from_sample(const saycan_msg_dds__Instruction_& sample);
CancelRequest from_sample(const saycan_msg_dds__Cancel_& sample);
ReloadRequest from_sample(const saycan_msg_dds__Reload_& sample);
// From a ROS 2 topic of the robot `robot_id`.
Instruction from_sample(const saycan_msgs_msg_dds__Instruction_& sample, const std::string& robot_id);
CancelRequest from_sample(const saycan_msgs_msg_dds__Cancel_& sample, const std::string& robot_id);
// None when the state is not one of the six names: not a status this service wrote.
std::optional<Status> from_sample(const saycan_msg_dds__Status_& sample);
ScoreTable from_sample(const saycan_msg_dds__ScoreTable_& sample);
SkillList from_sample(const saycan_msg_dds__Skills_& sample);
World from_sample(const saycan_msg_dds__World_& sample);
Owner from_sample(const saycan_msg_dds__Owner_& sample);

}  // namespace saycan::service
