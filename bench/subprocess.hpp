// Running another program and reading what it prints, for benchmarks that hold ours against
// a peer implementation run as its own process.
#pragma once

#include <string>
#include <vector>

namespace saycan::bench {

// Runs argv[0] (a path, not searched for on PATH) with the arguments that follow and returns
// everything it wrote on stdout; its stderr is the caller's. Throws std::runtime_error naming
// the program if it cannot be started, is killed by a signal or exits non-zero.
std::string run_program(const std::vector<std::string>& argv);

}  // namespace saycan::bench
