// A subscriber: the parent of readers that share its partitions.
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/participant.hpp"
#include "service/dds/qos.hpp"

namespace saycan::service::dds {

class Subscriber : public Entity {
 public:
  Subscriber(const Participant& participant, const Qos& qos)
      : Entity(dds_create_subscriber(participant.handle(), qos.get(), nullptr), "cannot create a subscriber") {}
};

}  // namespace saycan::service::dds
