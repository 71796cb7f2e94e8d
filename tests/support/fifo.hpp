// A FIFO for the tests that a reader must refuse. Opening one for reading blocks until a
// writer comes, so a reader that does not refuse it would hang the test; after `patience` a
// writer opens and closes it, the reader sees an empty file, and the test fails on its
// assertions instead of timing out.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace saycan::test {

class Fifo {
 public:
  explicit Fifo(std::filesystem::path path, std::chrono::seconds patience = std::chrono::seconds(5))
      : path_(std::move(path)) {
    if (::mkfifo(path_.c_str(), 0600) != 0) throw std::runtime_error("mkfifo " + path_.string() + " failed");
    unblocker_ = std::thread([this, patience] {
      std::unique_lock lock(mutex_);
      if (done_cv_.wait_for(lock, patience, [this] { return done_; })) return;
      const int fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
    });
  }
  ~Fifo() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    done_cv_.notify_all();
    unblocker_.join();
  }
  Fifo(const Fifo&) = delete;
  Fifo& operator=(const Fifo&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  bool done_ = false;
  std::thread unblocker_;
};

// Seconds since `start`, for the tests that bound how long a refusal takes.
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace saycan::test
