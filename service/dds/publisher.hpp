// A publisher: the parent of writers that share its partitions.
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/participant.hpp"
#include "service/dds/qos.hpp"

namespace saycan::service::dds {

class Publisher : public Entity {
 public:
  Publisher(const Participant& participant, const Qos& qos)
      : Entity(dds_create_publisher(participant.handle(), qos.get(), nullptr), "cannot create a publisher") {}
};

}  // namespace saycan::service::dds
