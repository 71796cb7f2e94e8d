#include "dashboard/event_stream.hpp"

#include "service/message_json.hpp"

#include <algorithm>

namespace saycan::dashboard {

std::string sse_event(const std::string& name, const nlohmann::json& data) {
  // On one line, so the data is one SSE line.
  return "event: " + name + "\ndata: " + service::dumped(data, -1) + "\n\n";
}

std::optional<std::string> EventStream::Subscription::next(std::chrono::milliseconds idle) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, idle, [&] { return closed_ || !queued_.empty(); });
  if (closed_) return std::nullopt;
  if (queued_.empty()) return std::string(": keep-alive\n\n");
  std::string out;
  out.swap(queued_);
  return out;
}

void EventStream::Subscription::push(const std::string& event) {
  std::lock_guard lock(mutex_);
  if (closed_) return;
  if (queued_.size() + event.size() > max_queued_bytes_) {
    closed_ = true;  // it fell behind: dropped, and handed the whole state when it comes back
    queued_.clear();
  } else {
    queued_ += event;
  }
  ready_.notify_all();
}

void EventStream::Subscription::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  queued_.clear();
  ready_.notify_all();
}

bool EventStream::Subscription::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

std::shared_ptr<EventStream::Subscription> EventStream::subscribe(const std::string& first) {
  std::lock_guard lock(mutex_);
  forget_closed();
  if (subscriptions_.size() >= max_subscribers_) return nullptr;
  auto subscription = std::make_shared<Subscription>(max_queued_bytes_ + first.size());
  subscription->push(first);
  subscriptions_.push_back(subscription);
  return subscription;
}

void EventStream::publish(const std::string& event) {
  std::lock_guard lock(mutex_);
  forget_closed();
  for (const auto& s : subscriptions_) s->push(event);
}

void EventStream::close() {
  std::lock_guard lock(mutex_);
  for (const auto& s : subscriptions_) s->close();
  subscriptions_.clear();
}

std::size_t EventStream::subscribers() const {
  std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(
      std::count_if(subscriptions_.begin(), subscriptions_.end(), [](const auto& s) { return !s->closed(); }));
}

void EventStream::forget_closed() {
  std::erase_if(subscriptions_, [](const auto& s) { return s->closed(); });
}

}  // namespace saycan::dashboard
