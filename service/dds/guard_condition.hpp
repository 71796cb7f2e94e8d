// A condition the program triggers itself, to wake a thread blocked on a waitset (to stop it).
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/participant.hpp"

namespace saycan::service::dds {

class GuardCondition : public Entity {
 public:
  explicit GuardCondition(const Participant& participant)
      : Entity(dds_create_guardcondition(participant.handle()), "cannot create a guard condition") {}

  void trigger() const { check(dds_set_guardcondition(handle(), true), "cannot trigger a guard condition"); }
  // Whether it was triggered; it is not any more.
  bool take() const {
    bool on = false;
    check(dds_take_guardcondition(handle(), &on), "cannot take a guard condition");
    return on;
  }
};

}  // namespace saycan::service::dds
