// Running a program as a user would, through the shell, with its exit status and what it
// printed on stdout and stderr.
#pragma once

#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace saycan::test {

struct Run {
  int exit = -1;
  std::string out, err;
};

// Runs a program with arguments (each quoted for the shell), capturing its output.
inline Run run(const std::vector<std::string>& argv) {
  TempDir dir;
  std::string command;
  for (const auto& a : argv) {
    std::string quoted = "'";
    for (const char c : a) {
      if (c == '\'') quoted += "'\\''";
      else quoted += c;
    }
    command += quoted + "' ";
  }
  command.append(">").append((dir / "out").string()).append(" 2>").append((dir / "err").string());
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, file_text(dir / "out"), file_text(dir / "err")};
}

}  // namespace saycan::test
