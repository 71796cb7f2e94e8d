// Running another program and reading what it prints, for benchmarks that hold ours against
// a peer implementation run as its own process.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace saycan::bench {

// How a program ran: what it wrote on stdout and how it ended.
struct ProgramRun {
  std::string output;
  bool timed_out = false;  // killed with SIGKILL when the time ran out
  int signal = 0;          // the signal that ended it, or 0
  int exit_status = 0;     // when it exited
};

// Runs argv[0] (a path) with the arguments that follow, killing it when it is still running
// after `timeout` (none: waits as long as it runs). Its stderr is the caller's. Throws
// std::runtime_error naming the program only when it cannot be started or waited for.
ProgramRun run_program_within(const std::vector<std::string>& argv, std::optional<std::chrono::milliseconds> timeout);

// Runs argv[0] (a path, not searched for on PATH) with the arguments that follow and returns
// everything it wrote on stdout; its stderr is the caller's. Throws std::runtime_error naming
// the program if it cannot be started, is killed by a signal or exits non-zero.
std::string run_program(const std::vector<std::string>& argv);

}  // namespace saycan::bench
