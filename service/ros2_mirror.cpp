#include "service/ros2_mirror.hpp"

#include "service/ros2_names.hpp"
#include "service/topics.hpp"

namespace saycan::service {

Ros2Mirror::Ros2Mirror(const dds::Participant& participant, const dds::Subscriber& cancel_subscriber,
                       const std::string& robot_id)
    : robot_id_(robot_id),
      instruction_(participant, saycan_msgs_msg_dds__Instruction__desc, ros2_topic(robot_id, "instruction"),
                   command_qos()),
      cancel_(participant, saycan_msgs_msg_dds__Cancel__desc, ros2_topic(robot_id, "cancel"), command_qos()),
      status_(participant, saycan_msgs_msg_dds__Status__desc, ros2_topic(robot_id, "status"), state_qos(kRos2Depth)),
      score_table_(participant, saycan_msgs_msg_dds__ScoreTable__desc, ros2_topic(robot_id, "score_table"),
                   state_qos(kRos2Depth)),
      skills_(participant, saycan_msgs_msg_dds__Skills__desc, ros2_topic(robot_id, "skills"), state_qos(1)),
      world_(participant, saycan_msgs_msg_dds__World__desc, ros2_topic(robot_id, "world"), state_qos(1)),
      owner_(participant, saycan_msgs_msg_dds__Owner__desc, ros2_topic(robot_id, "owner"), state_qos(1)),
      instruction_reader_(participant, instruction_, command_qos()),
      cancel_reader_(cancel_subscriber, cancel_, command_qos()),
      status_writer_(participant, status_, state_qos(kRos2Depth)),
      score_table_writer_(participant, score_table_, state_qos(kRos2Depth)),
      skills_writer_(participant, skills_, state_qos(1)),
      world_writer_(participant, world_, state_qos(1)),
      owner_writer_(participant, owner_, state_qos(1)),
      instruction_ready_(instruction_reader_),
      cancel_ready_(cancel_reader_) {}

void Ros2Mirror::attach(dds::WaitSet& waitset, dds_attach_t instruction_token, dds_attach_t cancel_token) const {
  waitset.attach(instruction_ready_, instruction_token);
  waitset.attach(cancel_ready_, cancel_token);
}

}  // namespace saycan::service
