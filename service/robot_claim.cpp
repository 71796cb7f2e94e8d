#include "service/robot_claim.hpp"

#include "service/dds/reader.hpp"
#include "service/host_name.hpp"
#include "service/terminal_text.hpp"
#include "service/wire.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <optional>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

namespace saycan::service {
namespace {

using namespace std::chrono_literals;

// Every announcement a reader keeps, whichever service wrote it: a robot's announcements
// share one instance (the key is the robot id), so a depth of one would let ours hide the other's.
constexpr int kAnnouncementsKept = 32;

bool process_exists(int pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

bool earlier(const Owner& a, const Owner& b) {
  return std::tie(a.started_ns, a.host, a.pid) < std::tie(b.started_ns, b.host, b.pid);
}

std::string since(long long started_ns) {
  const std::time_t t = static_cast<std::time_t>(started_ns / 1000000000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

// The earliest announcement for `self.robot_id` by a service that is still there, other than self.
std::optional<Owner> earlier_owner(const dds::Reader<saycan_msg_dds__Owner_>& reader, const Owner& self) {
  std::vector<void*> buffers(kAnnouncementsKept, nullptr);
  std::vector<dds_sample_info_t> infos(kAnnouncementsKept);
  const int n = dds_read(reader.handle(), buffers.data(), infos.data(), buffers.size(),
                         static_cast<std::uint32_t>(buffers.size()));
  if (n < 0) throw std::runtime_error(std::string("cannot read rt/saycan/owner: ") + dds_strretcode(n));
  std::optional<Owner> found;
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto owner = from_sample(*static_cast<const saycan_msg_dds__Owner_*>(buffers[i]));
    if (owner.robot_id != self.robot_id || (owner.host == self.host && owner.pid == self.pid)) continue;
    if (!earlier(owner, self)) continue;  // the later one gives way, and that is the other
    if (owner.host == self.host && !process_exists(owner.pid)) continue;  // killed here, lease not yet run out
    dds_builtintopic_endpoint_t* writer =
        dds_get_matched_publication_data(reader.handle(), infos[i].publication_handle);
    if (writer == nullptr) continue;  // stopped
    dds_builtintopic_free_endpoint(writer);
    if (!found || earlier(owner, *found)) found = owner;
  }
  if (n > 0) dds_return_loan(reader.handle(), buffers.data(), n);
  return found;
}

}  // namespace

RobotClaim::RobotClaim(const dds::Entity& publisher, const dds::Entity& subscriber, const Topics& topics,
                       const std::string& robot_id, std::chrono::milliseconds listen)
    : writer_(publisher, topics.owner, state_qos(1)) {
  const dds::Reader<saycan_msg_dds__Owner_> reader(subscriber, topics.owner, state_qos(kAnnouncementsKept));
  self_ = {robot_id, host_name(), static_cast<int>(::getpid()),
           std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
               .count()};
  write(writer_, self_);
  const auto deadline = std::chrono::steady_clock::now() + listen;
  for (;;) {
    if (const auto other = earlier_owner(reader, self_)) {
      throw std::runtime_error("robot id '" + robot_id +
                               "' is already served on this DDS domain by saycan serve on host " +
                               terminal_text(other->host) + ", pid " + std::to_string(other->pid) + ", since " +
                               since(other->started_ns) + "; stop it first or give this one another --robot-id");
    }
    if (std::chrono::steady_clock::now() >= deadline) return;
    std::this_thread::sleep_for(50ms);
  }
}

}  // namespace saycan::service
