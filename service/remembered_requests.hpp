// The request ids a service has answered, each with where it last stood: so that a resent id
// runs once and is answered, and a cancel finds its request. Only the most recent ones are
// kept, kRememberedRequests by default (the oldest is forgotten first), and each by a 64-bit
// hash of its text rather than the text, so that what a service holds of its history stays
// bounded however long its log grows: about 64 bytes an id, 6.4 MB for 100,000. A forgotten id
// sent again is taken as a new request. Two ids with one hash would be taken for one; for
// 100,000 ids the odds are about 3 in 10^10.
#pragma once

#include "service/messages.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string_view>
#include <unordered_map>

namespace saycan::service {

inline constexpr std::size_t kRememberedRequests = 100000;

class RememberedRequests {
 public:
  struct Seen {
    RequestState state = RequestState::accepted;
    int step = 0;
    // The identity that sent it, when secured and known.
    std::optional<std::array<std::uint8_t, 6>> sender;
  };

  explicit RememberedRequests(std::size_t limit = kRememberedRequests) : limit_(limit) {}

  // Where `id` stands now: a new id is added, the oldest forgotten past the limit; a known one
  // keeps its place in line.
  void remember(std::string_view id, const Seen& seen);
  Seen* find(std::string_view id);
  const Seen* find(std::string_view id) const;

  std::size_t size() const { return seen_.size(); }
  std::size_t limit() const { return limit_; }
  // How many were forgotten to stay within the limit.
  std::size_t forgotten() const { return forgotten_; }

 private:
  std::size_t limit_;
  std::size_t forgotten_ = 0;
  std::unordered_map<std::uint64_t, Seen> seen_;  // by hash
  std::deque<std::uint64_t> order_;               // oldest first
};

}  // namespace saycan::service
