// `saycan serve` as a child process, for the service benchmark and the integration tests:
// started with its options, ready once it printed its ready line, stopped with SIGTERM (or
// killed) and reaped with the object. What it prints (stdout and stderr) is kept.
#pragma once

#include "base/child_process.hpp"

#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace saycan::service {

class ServeProcess {
 public:
  // Runs `saycan serve OPTIONS...` (saycan: the binary's path; no --json among the options)
  // and waits up to `timeout` for its ready line. Throws std::runtime_error with what it printed when it exits or times
  // out.
  ServeProcess(const std::string& saycan, const std::vector<std::string>& options,
               std::chrono::milliseconds timeout = std::chrono::seconds(30));
  ~ServeProcess();
  ServeProcess(const ServeProcess&) = delete;
  ServeProcess& operator=(const ServeProcess&) = delete;

  // SIGTERM, then waits for the exit; the exit status (128 + signal when killed by one).
  int stop();
  // SIGKILL: dies at once, as in a crash.
  void kill();
  // Sends `signal` (SIGHUP: read the plugins again) and returns at once.
  void send_signal(int signal) const;

  // Its process id; -1 once it has been reaped.
  pid_t pid() const { return child_.pid(); }

  // Everything printed so far.
  std::string output() const;
  // Waits until the output holds `text`; false when `timeout` passed first.
  bool wait_for_output(const std::string& text, std::chrono::milliseconds timeout) const;

 private:
  int signal_and_reap(int signal);

  base::ChildProcess child_;
  mutable std::mutex mutex_;
  mutable std::condition_variable grew_;
  std::string output_;
  bool closed_ = false;
  std::thread reader_;
};

}  // namespace saycan::service
