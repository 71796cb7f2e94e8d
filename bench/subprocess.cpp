#include "bench/subprocess.hpp"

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

namespace saycan::bench {
namespace {

// Both ends of a pipe, closed with the object.
class Pipe {
 public:
  Pipe() {
    if (::pipe(fds_) != 0) throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
  }
  ~Pipe() {
    close_read();
    close_write();
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  int read_end() const { return fds_[0]; }
  int write_end() const { return fds_[1]; }
  void close_read() { close_end(fds_[0]); }
  void close_write() { close_end(fds_[1]); }

 private:
  static void close_end(int& fd) {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
  int fds_[2] = {-1, -1};
};

class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&actions_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

}  // namespace

ProgramRun run_program_within(const std::vector<std::string>& argv, std::optional<std::chrono::milliseconds> timeout) {
  if (argv.empty()) throw std::invalid_argument("run_program: no program");
  const std::string& program = argv[0];
  std::vector<char*> c_argv;
  for (const auto& a : argv) c_argv.push_back(const_cast<char*>(a.c_str()));
  c_argv.push_back(nullptr);

  Pipe out;
  FileActions actions;
  posix_spawn_file_actions_adddup2(actions.get(), out.write_end(), STDOUT_FILENO);
  posix_spawn_file_actions_addclose(actions.get(), out.read_end());
  posix_spawn_file_actions_addclose(actions.get(), out.write_end());
  pid_t pid = 0;
  if (const int error = posix_spawn(&pid, program.c_str(), actions.get(), nullptr, c_argv.data(), environ); error != 0) {
    throw std::runtime_error(program + ": cannot be started: " + std::strerror(error));
  }
  out.close_write();

  ProgramRun run;
  int read_error = 0;
  const auto deadline = std::chrono::steady_clock::now() + timeout.value_or(std::chrono::milliseconds(0));
  char buffer[1 << 16];
  for (;;) {
    if (timeout) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      pollfd ready{out.read_end(), POLLIN, 0};
      const int polled = left.count() > 0 ? ::poll(&ready, 1, static_cast<int>(left.count())) : 0;
      if (polled < 0 && errno == EINTR) continue;
      if (polled == 0) {
        ::kill(pid, SIGKILL);
        run.timed_out = true;
        break;
      }
    }
    const ssize_t n = ::read(out.read_end(), buffer, sizeof buffer);
    if (n > 0) {
      run.output.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      read_error = n < 0 ? errno : 0;
      break;
    }
  }
  // Reaped even when reading failed, so that no zombie is left behind; within the time left,
  // since a program may close its output and go on running.
  out.close_read();
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, timeout && !run.timed_out ? WNOHANG : 0);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw std::runtime_error(program + ": cannot wait for it: " + std::strerror(errno));
    if (done == 0 && std::chrono::steady_clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      run.timed_out = true;
    } else if (done == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  if (read_error != 0) throw std::runtime_error(program + ": cannot read its output: " + std::strerror(read_error));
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

}  // namespace saycan::bench
