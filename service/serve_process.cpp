#include "service/serve_process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace saycan::service {

ServeProcess::ServeProcess(const std::string& saycan, const std::vector<std::string>& options, std::chrono::milliseconds timeout) {
  std::vector<std::string> argv = {saycan, "serve"};
  argv.insert(argv.end(), options.begin(), options.end());
  std::vector<char*> c_argv;
  for (auto& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  // The child starts with no signal blocked, whatever this process blocks.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  const int error = posix_spawn(&pid_, saycan.c_str(), &actions, &attributes, c_argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fds[1]);
  if (error != 0) {
    ::close(fds[0]);
    throw std::runtime_error(saycan + ": cannot be started: " + std::strerror(error));
  }
  out_fd_ = fds[0];
  reader_ = std::thread([this] {
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::read(out_fd_, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      std::lock_guard lock(mutex_);
      if (n <= 0) {
        closed_ = true;
        grew_.notify_all();
        return;
      }
      output_.append(buffer, static_cast<std::size_t>(n));
      grew_.notify_all();
    }
  });

  std::unique_lock lock(mutex_);
  const bool ready = grew_.wait_for(lock, timeout, [&] { return closed_ || output_.find(" ready on DDS domain ") != std::string::npos; });
  if (!ready || closed_) {
    const std::string printed = output_;
    lock.unlock();
    signal_and_reap(SIGKILL);
    throw std::runtime_error("saycan serve " + std::string(ready ? "exited" : "was not ready in time") + "; it printed:\n" + printed);
  }
}

ServeProcess::~ServeProcess() {
  if (pid_ > 0) signal_and_reap(SIGTERM);
}

int ServeProcess::stop() { return signal_and_reap(SIGTERM); }

void ServeProcess::kill() { signal_and_reap(SIGKILL); }

void ServeProcess::send_signal(int signal) const {
  if (pid_ > 0) ::kill(pid_, signal);
}

int ServeProcess::signal_and_reap(int signal) {
  if (pid_ > 0) {
    ::kill(pid_, signal);
    // A service that does not stop within 20 s is killed: the caller must not hang.
    for (int waited_ms = 0; ::waitpid(pid_, &status_, WNOHANG) == 0; waited_ms += 10) {
      if (waited_ms == 20000) ::kill(pid_, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid_ = -1;
  }
  if (reader_.joinable()) reader_.join();
  if (out_fd_ >= 0) ::close(out_fd_);
  out_fd_ = -1;
  return WIFSIGNALED(status_) ? 128 + WTERMSIG(status_) : WEXITSTATUS(status_);
}

std::string ServeProcess::output() const {
  std::lock_guard lock(mutex_);
  return output_;
}

bool ServeProcess::wait_for_output(const std::string& text, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return grew_.wait_for(lock, timeout, [&] { return output_.find(text) != std::string::npos; });
}

}  // namespace saycan::service
