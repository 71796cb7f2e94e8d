// Another program run as a child process: the one way saycan starts one, for the peer
// benchmarks, the plugin check and the service run as a process of its own.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace saycan::base {

// A running child: argv[0] (a path, not searched for on PATH) with the arguments that follow,
// started with no signal blocked whatever this process blocks, its stdout (and its stderr, when
// asked) going into a pipe this process reads. Killed with SIGKILL and reaped with the object
// when still running, so that no zombie is left.
class ChildProcess {
 public:
  enum class Stderr { inherited, into_output };

  // Throws std::runtime_error naming the program when it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, Stderr stderr_goes);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }      // -1 once reaped
  int output() const { return out_fd_; }  // the read end of its output, -1 once closed
  void close_output();
  void signal(int signal) const;

  // Waits for it to end, killing it with SIGKILL once `kill_at` has passed (none: waits as long
  // as it runs); its wait status. killed() says whether the deadline did it. Throws
  // std::runtime_error when it cannot be waited for.
  int reap(std::optional<std::chrono::steady_clock::time_point> kill_at);
  bool killed() const { return killed_; }

 private:
  std::string program_;
  pid_t pid_ = -1;
  int out_fd_ = -1;
  int status_ = 0;
  bool killed_ = false;
};

// How a program ran to its end: what it wrote on stdout and how it ended.
struct ProgramRun {
  std::string output;
  bool timed_out = false;  // killed with SIGKILL when the time ran out
  int signal = 0;          // the signal that ended it, or 0
  int exit_status = 0;     // when it exited
};

// Runs argv[0] with the arguments that follow, killing it when it is still running after
// `timeout` (none: waits as long as it runs). Its stderr is the caller's. Throws
// std::runtime_error naming the program only when it cannot be started or waited for.
ProgramRun run_program_within(const std::vector<std::string>& argv, std::optional<std::chrono::milliseconds> timeout);

// The same without a timeout, returning everything it wrote on stdout. Throws
// std::runtime_error naming the program if it cannot be started, is killed by a signal or
// exits non-zero.
std::string run_program(const std::vector<std::string>& argv);

}  // namespace saycan::base
