#include "service/request_id.hpp"

#include <cstdint>
#include <cstdio>
#include <random>

namespace saycan::service {

std::string new_request_id() {
  // One generator per thread, seeded from the system's entropy: ids of concurrent clients of
  // one process differ too.
  thread_local std::mt19937_64 rng([] {
    std::random_device device;
    return (static_cast<std::uint64_t>(device()) << 32) ^ device();
  }());
  const std::uint64_t hi = (rng() & ~0xF000ULL) | 0x4000ULL;                         // version 4
  const std::uint64_t lo = (rng() & 0x3FFFFFFFFFFFFFFFULL) | 0x8000000000000000ULL;  // variant 10
  char text[37];
  std::snprintf(text, sizeof text, "%08llx-%04llx-%04llx-%04llx-%012llx", static_cast<unsigned long long>(hi >> 32),
                static_cast<unsigned long long>((hi >> 16) & 0xFFFF), static_cast<unsigned long long>(hi & 0xFFFF),
                static_cast<unsigned long long>(lo >> 48), static_cast<unsigned long long>(lo & 0xFFFFFFFFFFFFULL));
  return text;
}

}  // namespace saycan::service
