// One service per robot id on a domain. Two services that answer for one robot both execute
// every request, and a client's result mixes their steps; so a service announces itself on
// rt/saycan/owner before it serves, listens for a while, and refuses to start when it hears
// an earlier service of the same robot id that is still there. Whichever announced itself
// first keeps the robot, however close together the two started.
//
// "Still there" is the announcing writer still matched: a service that stopped took its
// writer with it. A killed one stays matched until its DDS lease runs out (10 s by default);
// one on this host whose process is gone is known to be gone at once, so that a service
// killed and started again on the same machine starts without waiting.
#pragma once

#include "service/dds/participant.hpp"
#include "service/dds/writer.hpp"
#include "service/messages.hpp"
#include "service/topics.hpp"

#include <chrono>
#include <string>

namespace saycan::service {

// How long a starting service listens for another one: discovery on one network takes
// milliseconds, and the earlier service's announcement follows at once (transient-local).
inline constexpr std::chrono::milliseconds kClaimListen{1000};

class RobotClaim {
 public:
  // Announces this process as the service of `robot_id` and listens for `listen`, writing and
  // reading in the partitions of `publisher` and `subscriber` (a participant: the default one). Throws
  // std::runtime_error naming the other service (its host, pid and start) when there is one.
  RobotClaim(const dds::Entity& publisher, const dds::Entity& subscriber, const Topics& topics,
             const std::string& robot_id, std::chrono::milliseconds listen = kClaimListen);

  // This service's announcement.
  const Owner& owner() const { return self_; }

 private:
  dds::Writer<saycan_msg_dds__Owner_> writer_;
  Owner self_;
};

}  // namespace saycan::service
