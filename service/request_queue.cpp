#include "service/request_queue.hpp"

#include <algorithm>

namespace saycan::service {

bool RequestQueue::full() const {
  std::lock_guard lock(mutex_);
  return waiting_.size() >= limit_;
}

bool RequestQueue::push(Request request) {
  {
    std::lock_guard lock(mutex_);
    if (closed_ || waiting_.size() >= limit_) return false;
    waiting_.push_back(std::move(request));
  }
  changed_.notify_all();
  return true;
}

std::optional<Request> RequestQueue::pop() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return closed_ || !waiting_.empty(); });
  if (closed_) return std::nullopt;
  Request next = std::move(waiting_.front());
  waiting_.pop_front();
  running_ = next.id;
  cancel_running_ = false;
  return next;
}

void RequestQueue::finish() {
  std::lock_guard lock(mutex_);
  running_.reset();
  cancel_running_ = false;
}

bool RequestQueue::sleep_unless_canceled(std::chrono::nanoseconds time) {
  std::unique_lock lock(mutex_);
  return !changed_.wait_for(lock, time, [&] { return cancel_running_.load(); });
}

RequestQueue::Canceled RequestQueue::cancel(const std::string& id) {
  {
    std::lock_guard lock(mutex_);
    if (running_ == id) {
      cancel_running_ = true;
    } else {
      const auto it = std::find_if(waiting_.begin(), waiting_.end(), [&](const Request& r) { return r.id == id; });
      if (it == waiting_.end()) return Canceled::unknown;
      waiting_.erase(it);
      return Canceled::waiting;
    }
  }
  changed_.notify_all();
  return Canceled::running;
}

std::vector<Request> RequestQueue::close() {
  std::vector<Request> left;
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    if (running_) cancel_running_ = true;
    left.assign(std::make_move_iterator(waiting_.begin()), std::make_move_iterator(waiting_.end()));
    waiting_.clear();
  }
  changed_.notify_all();
  return left;
}

}  // namespace saycan::service
