// An exclusive lock on a run log directory (flock on DIR/serve.lock), held while a service
// writes there: two services on one directory would write two final statuses per request and
// each answer for the other's unfinished ones on restart. The lock file names the holder, so
// that the one refused can say who. The kernel lets go of the lock when the holder exits,
// however it exits, so a killed service leaves nothing to clean up.
#pragma once

#include <filesystem>
#include <string>

namespace saycan::service {

class LogDirectoryLock {
 public:
  // Takes the lock (making DIR), or throws std::runtime_error naming DIR and the holder.
  // `holder`: what the lock file says of this process, one line.
  LogDirectoryLock(const std::filesystem::path& dir, const std::string& holder);
  ~LogDirectoryLock();
  LogDirectoryLock(const LogDirectoryLock&) = delete;
  LogDirectoryLock& operator=(const LogDirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace saycan::service
