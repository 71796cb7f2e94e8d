// A topic of samples of the C type `Sample` that idlc generated, described by its descriptor
// (saycan_msg_dds__Instruction__desc for saycan_msg_dds__Instruction_).
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/participant.hpp"
#include "service/dds/qos.hpp"

#include <string>

namespace saycan::service::dds {

template <class Sample> class Topic : public Entity {
 public:
  Topic(const Participant& participant, const dds_topic_descriptor_t& descriptor, const std::string& name,
        const Qos& qos)
      : Entity(dds_create_topic(participant.handle(), &descriptor, name.c_str(), qos.get(), nullptr),
               "cannot create topic " + name),
        name_(name) {}

  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

}  // namespace saycan::service::dds
