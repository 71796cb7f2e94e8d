#include "service/topics.hpp"

namespace saycan::service {

dds::Qos command_qos() { return dds::Qos().reliable().volatile_().keep_all(); }

dds::Qos state_qos(int depth) { return dds::Qos().reliable().transient_local().keep_last(depth); }

Topics::Topics(const dds::Participant& participant)
    : instruction(participant, saycan_msg_dds__Instruction__desc, "rt/saycan/instruction", command_qos()),
      cancel(participant, saycan_msg_dds__Cancel__desc, "rt/saycan/cancel", command_qos()),
      status(participant, saycan_msg_dds__Status__desc, "rt/saycan/status", state_qos(kStatusDepth)),
      score_table(participant, saycan_msg_dds__ScoreTable__desc, "rt/saycan/score_table", state_qos(kScoreTableDepth)),
      skills(participant, saycan_msg_dds__Skills__desc, "rt/saycan/skills", state_qos(1)),
      world(participant, saycan_msg_dds__World__desc, "rt/saycan/world", state_qos(1)),
      owner(participant, saycan_msg_dds__Owner__desc, "rt/saycan/owner", state_qos(1)) {}

dds::Topic<saycan_msg_dds__Reload_> reload_topic(const dds::Participant& participant) {
  return {participant, saycan_msg_dds__Reload__desc, kReloadTopic, command_qos()};
}

}  // namespace saycan::service
