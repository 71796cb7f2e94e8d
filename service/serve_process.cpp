#include "service/serve_process.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

namespace saycan::service {
namespace {

std::vector<std::string> serve_argv(const std::string& saycan, const std::vector<std::string>& options) {
  std::vector<std::string> argv = {saycan, "serve"};
  argv.insert(argv.end(), options.begin(), options.end());
  return argv;
}

}  // namespace

ServeProcess::ServeProcess(const std::string& saycan, const std::vector<std::string>& options,
                           std::chrono::milliseconds timeout)
    : child_(serve_argv(saycan, options), base::ChildProcess::Stderr::into_output) {
  reader_ = std::thread([this] {
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::read(child_.output(), buffer, sizeof buffer);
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
  const bool ready = grew_.wait_for(
      lock, timeout, [&] { return closed_ || output_.find(" ready on DDS domain ") != std::string::npos; });
  if (!ready || closed_) {
    const std::string printed = output_;
    lock.unlock();
    signal_and_reap(SIGKILL);
    throw std::runtime_error("saycan serve " + std::string(ready ? "exited" : "was not ready in time") +
                             "; it printed:\n" + printed);
  }
}

ServeProcess::~ServeProcess() {
  if (child_.pid() > 0) signal_and_reap(SIGTERM);
}

int ServeProcess::stop() { return signal_and_reap(SIGTERM); }

void ServeProcess::kill() { signal_and_reap(SIGKILL); }

void ServeProcess::send_signal(int signal) const { child_.signal(signal); }

int ServeProcess::signal_and_reap(int signal) {
  child_.signal(signal);
  // A service that does not stop within 20 s is killed: the caller must not hang.
  const int status = child_.reap(std::chrono::steady_clock::now() + std::chrono::seconds(20));
  // The reader ends at the end of the output, once the service (and any child of its that
  // shares its stderr) has gone.
  if (reader_.joinable()) reader_.join();
  child_.close_output();
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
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
