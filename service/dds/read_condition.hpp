// A condition that is triggered while a reader holds samples, for a waitset.
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/reader.hpp"

namespace saycan::service::dds {

class ReadCondition : public Entity {
 public:
  template <class Sample>
  explicit ReadCondition(const Reader<Sample>& reader)
      : Entity(dds_create_readcondition(reader.handle(), DDS_ANY_STATE), "cannot create a read condition") {}
};

}  // namespace saycan::service::dds
