#include "service/remembered_requests.hpp"

#include <functional>

namespace saycan::service {
namespace {

std::uint64_t key(std::string_view id) {
  static_assert(sizeof(std::size_t) == sizeof(std::uint64_t), "the odds of two ids sharing a hash assume 64 bits");
  return std::hash<std::string_view>{}(id);
}

}  // namespace

void RememberedRequests::remember(std::string_view id, const Seen& seen) {
  const auto k = key(id);
  if (const auto [it, added] = seen_.insert_or_assign(k, seen); !added) return;
  order_.push_back(k);
  while (order_.size() > limit_) {
    seen_.erase(order_.front());
    order_.pop_front();
    ++forgotten_;
  }
}

RememberedRequests::Seen* RememberedRequests::find(std::string_view id) {
  const auto it = seen_.find(key(id));
  return it == seen_.end() ? nullptr : &it->second;
}

const RememberedRequests::Seen* RememberedRequests::find(std::string_view id) const {
  const auto it = seen_.find(key(id));
  return it == seen_.end() ? nullptr : &it->second;
}

}  // namespace saycan::service
