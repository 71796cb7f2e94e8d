// Resident memory of the running process, for benchmarks that report it. Header-only so
// that the llama.cpp peer program, which links nothing of ours, reports it the same way.
#pragma once

#include <fstream>
#include <string>

namespace saycan::bench {

// VmRSS of /proc/self/status in MiB; 0 where there is no /proc.
inline double resident_memory_mb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // the value is in kB
  }
  return 0.0;
}

}  // namespace saycan::bench
