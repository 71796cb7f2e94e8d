// The requests of one robot: those waiting, in arrival order and at most `limit` of them, and
// the one running. A thread takes them one at a time; cancelling removes a waiting request at
// once and flags the running one, which its planner sees between steps.
#pragma once

#include "planner/mode.hpp"
#include "service/messages.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace saycan::service {

// An accepted request, its fields checked.
struct Request {
  std::string id;
  std::string text;  // as the planner will write it in the prompt
  planner::Mode mode = planner::Mode::saycan;
  int step_limit = 0;
};

class RequestQueue {
 public:
  explicit RequestQueue(std::size_t limit) : limit_(limit) {}

  std::size_t limit() const { return limit_; }
  bool full() const;
  // False, leaving it out, when the queue is full or closed.
  bool push(Request request);

  // Blocks until a request waits, which becomes the running one, or the queue is closed.
  std::optional<Request> pop();
  // The running request ended.
  void finish();
  // Set while the running request should stop.
  const std::atomic<bool>& cancel_flag() const { return cancel_running_; }
  // Sleeps up to `time` unless the running request is canceled meanwhile; false if it was.
  bool sleep_unless_canceled(std::chrono::nanoseconds time);

  enum class Canceled { waiting, running, unknown };
  // A waiting request leaves the queue; the running one is flagged; any other id is unknown.
  Canceled cancel(const std::string& id);

  // No more requests: the waiting ones are handed back, the running one is flagged, and pop()
  // returns none from now on.
  std::vector<Request> close();

 private:
  const std::size_t limit_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Request> waiting_;
  std::optional<std::string> running_;
  std::atomic<bool> cancel_running_{false};
  bool closed_ = false;
};

}  // namespace saycan::service
