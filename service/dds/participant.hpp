// A domain participant: the root of every other entity of a process on one DDS domain. The
// domain's configuration comes from CYCLONEDDS_URI as usual.
#pragma once

#include "service/dds/entity.hpp"

#include <string>

namespace saycan::service::dds {

class Participant : public Entity {
 public:
  explicit Participant(dds_domainid_t domain)
      : Entity(dds_create_participant(domain, nullptr, nullptr), "cannot join DDS domain " + std::to_string(domain)) {}
};

}  // namespace saycan::service::dds
