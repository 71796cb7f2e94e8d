#include "service/log_directory_lock.hpp"

#include "service/terminal_text.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace saycan::service {
namespace {

constexpr std::size_t kMaxHolderBytes = 512;

std::string holder_of(int fd) {
  char text[kMaxHolderBytes] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string out =
      n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string("a process that did not say who it is");
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return terminal_text(out);
}

}  // namespace

LogDirectoryLock::LogDirectoryLock(const std::filesystem::path& dir, const std::string& holder) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot make the log directory " + dir.string() + ": " + ec.message());
  const auto path = dir / "serve.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string other = error == EWOULDBLOCK ? holder_of(fd_) : "";
    ::close(fd_);
    if (error == EWOULDBLOCK) {
      throw std::runtime_error("the log directory " + dir.string() + " is in use by " + other +
                               "; give this service another --log");
    }
    throw std::runtime_error("cannot lock " + path.string() + ": " + std::strerror(error));
  }
  const std::string line = holder + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())) {
    const int error = errno;
    ::close(fd_);
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(error));
  }
}

LogDirectoryLock::~LogDirectoryLock() { ::close(fd_); }

}  // namespace saycan::service
