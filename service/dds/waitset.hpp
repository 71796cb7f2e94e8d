// A waitset: blocks one thread until one of the conditions attached to it triggers, and says
// which by the token each was attached with.
#pragma once

#include "service/dds/entity.hpp"
#include "service/dds/participant.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <vector>

namespace saycan::service::dds {

class WaitSet : public Entity {
 public:
  explicit WaitSet(const Participant& participant)
      : Entity(dds_create_waitset(participant.handle()), "cannot create a waitset") {}

  void attach(const Entity& condition, dds_attach_t token) {
    check(dds_waitset_attach(handle(), condition.handle(), token), "cannot attach a condition to a waitset");
  }

  // The tokens of the conditions that triggered; none when `timeout` passed first.
  std::vector<dds_attach_t> wait(std::chrono::nanoseconds timeout) const {
    std::array<dds_attach_t, 16> triggered{};
    const auto n = check(
        dds_waitset_wait(handle(), triggered.data(), triggered.size(), static_cast<dds_duration_t>(timeout.count())),
        "cannot wait on a waitset");
    return {triggered.begin(),
            triggered.begin() + std::min<std::size_t>(static_cast<std::size_t>(n), triggered.size())};
  }
};

}  // namespace saycan::service::dds
