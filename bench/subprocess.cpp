#include "bench/subprocess.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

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

std::string run_program(const std::vector<std::string>& argv) {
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

  std::string text;
  int read_error = 0;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(out.read_end(), buffer, sizeof buffer);
    if (n > 0) {
      text.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      read_error = n < 0 ? errno : 0;
      break;
    }
  }
  // Reaped even when reading failed, so that no zombie is left behind.
  out.close_read();
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(program + ": cannot wait for it: " + std::strerror(errno));
  }
  if (read_error != 0) throw std::runtime_error(program + ": cannot read its output: " + std::strerror(read_error));
  if (WIFSIGNALED(status)) throw std::runtime_error(program + " was killed by signal " + std::to_string(WTERMSIG(status)));
  if (WEXITSTATUS(status) != 0) throw std::runtime_error(program + " exited with status " + std::to_string(WEXITSTATUS(status)));
  return text;
}

}  // namespace saycan::bench
