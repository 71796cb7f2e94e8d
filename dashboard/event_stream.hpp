// The Server-Sent Events that `GET /api/events` streams: every event published goes to every
// subscriber's queue, in order. Both the number of subscribers and each one's queue are
// bounded: a browser that stops reading is dropped (its EventSource connects again and is
// handed the whole state anew) rather than holding memory.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace saycan::dashboard {

// One event as it goes on the stream: "event: NAME\ndata: JSON\n\n".
std::string sse_event(const std::string& name, const nlohmann::json& data);

class EventStream {
 public:
  class Subscription {
   public:
    explicit Subscription(std::size_t max_queued_bytes) : max_queued_bytes_(max_queued_bytes) {}
    // What was published since the last call, as one chunk; a ": keep-alive" comment once
    // `idle` passed without any (so that a dead connection shows); nothing once closed.
    std::optional<std::string> next(std::chrono::milliseconds idle);
    void close();
    bool closed() const;

   private:
    friend class EventStream;
    void push(const std::string& event);

    const std::size_t max_queued_bytes_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::string queued_;
    bool closed_ = false;
  };

  EventStream(std::size_t max_subscribers, std::size_t max_queued_bytes)
      : max_subscribers_(max_subscribers), max_queued_bytes_(max_queued_bytes) {}

  // A new subscriber whose queue starts with `first` (the state so far); null when there are
  // already as many as allowed.
  std::shared_ptr<Subscription> subscribe(const std::string& first);
  void publish(const std::string& event);
  // Closes every subscription (the server is stopping).
  void close();
  std::size_t subscribers() const;

 private:
  void forget_closed();

  const std::size_t max_subscribers_, max_queued_bytes_;
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<Subscription>> subscriptions_;
};

}  // namespace saycan::dashboard
