// A domain participant: the root of every other entity of a process on one DDS domain. The
// domain's configuration comes from CYCLONEDDS_URI as usual; the participant's QoS may add its
// own DDS Security identity (service/security_identity.hpp).
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/qos.hpp"

#include <string>

namespace saycan::service::dds {

class Participant : public Entity {
 public:
  explicit Participant(dds_domainid_t domain, const Qos& qos = Qos())
      : Entity(dds_create_participant(domain, qos.get(), nullptr), "cannot join DDS domain " + std::to_string(domain)) {
  }
};

}  // namespace saycan::service::dds
