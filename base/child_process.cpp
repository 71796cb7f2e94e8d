#include "base/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace saycan::base {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, Stderr stderr_goes) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: no program");
  program_ = argv[0];
  std::vector<char*> c_argv;
  for (const auto& a : argv) c_argv.push_back(const_cast<char*>(a.c_str()));
  c_argv.push_back(nullptr);

  // Close-on-exec, so that no other child started meanwhile holds the write end open.
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  if (stderr_goes == Stderr::into_output) posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  // A service blocks the signals it waits for; its children must still die of them.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  const int error = posix_spawn(&pid_, program_.c_str(), &actions, &attributes, c_argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fds[1]);
  if (error != 0) {
    ::close(fds[0]);
    pid_ = -1;
    throw std::runtime_error(program_ + ": cannot be started: " + std::strerror(error));
  }
  out_fd_ = fds[0];
}

ChildProcess::~ChildProcess() {
  close_output();
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    try {
      reap(std::nullopt);
    } catch (const std::runtime_error&) {  // nothing left to wait for
    }
  }
}

void ChildProcess::close_output() {
  if (out_fd_ >= 0) ::close(out_fd_);
  out_fd_ = -1;
}

void ChildProcess::signal(int signal) const {
  if (pid_ > 0) ::kill(pid_, signal);
}

int ChildProcess::reap(std::optional<std::chrono::steady_clock::time_point> kill_at) {
  while (pid_ > 0) {
    const pid_t done = ::waitpid(pid_, &status_, kill_at && !killed_ ? WNOHANG : 0);
    if (done == pid_) {
      pid_ = -1;
    } else if (done < 0 && errno != EINTR) {
      throw std::runtime_error(program_ + ": cannot wait for it: " + std::strerror(errno));
    } else if (done == 0 && std::chrono::steady_clock::now() >= *kill_at) {
      ::kill(pid_, SIGKILL);
      killed_ = true;
    } else if (done == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  return status_;
}

ProgramRun run_program_within(const std::vector<std::string>& argv, std::optional<std::chrono::milliseconds> timeout) {
  ChildProcess child(argv, ChildProcess::Stderr::inherited);
  ProgramRun run;
  int read_error = 0;
  const auto deadline = std::chrono::steady_clock::now() + timeout.value_or(std::chrono::milliseconds(0));
  char buffer[1 << 16];
  for (;;) {
    if (timeout) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      pollfd ready{child.output(), POLLIN, 0};
      const int polled = left.count() > 0 ? ::poll(&ready, 1, static_cast<int>(left.count())) : 0;
      if (polled < 0 && errno == EINTR) continue;
      if (polled == 0) break;
    }
    const ssize_t n = ::read(child.output(), buffer, sizeof buffer);
    if (n > 0) {
      run.output.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      read_error = n < 0 ? errno : 0;
      break;
    }
  }
  // Reaped even when reading failed; within the time left, since a program may close its
  // output and go on running.
  child.close_output();
  const int status = child.reap(timeout ? std::optional(deadline) : std::nullopt);
  run.timed_out = child.killed();
  if (read_error != 0) throw std::runtime_error(argv[0] + ": cannot read its output: " + std::strerror(read_error));
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  if (WIFEXITED(status)) run.exit_status = WEXITSTATUS(status);
  return run;
}

std::string run_program(const std::vector<std::string>& argv) {
  ProgramRun run = run_program_within(argv, std::nullopt);
  if (run.signal != 0) throw std::runtime_error(argv[0] + " was killed by signal " + std::to_string(run.signal));
  if (run.exit_status != 0)
    throw std::runtime_error(argv[0] + " exited with status " + std::to_string(run.exit_status));
  return std::move(run.output);
}

}  // namespace saycan::base
