// libFuzzer entry for the hull cache reader: any input must decode to a closed hull or be
// refused, never read past its end; the digest is taken from the input itself, so that inputs
// reach past the header. A hull that decodes is written out again and must give the same bytes.
#include "sim/hull_cache.hpp"

#include <cstdlib>
#include <cstring>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::uint64_t digest = 0;
  if (size >= 20) {
    for (int i = 0; i < 8; ++i) digest |= static_cast<std::uint64_t>(data[12 + i]) << (8 * i);
  }
  const auto hull = saycan::sim::decode_hull(std::span(data, size), digest, std::size_t{1} << 16);
  if (!hull) return 0;
  if (!saycan::sim::is_closed_hull(*hull)) std::abort();
  const auto again = saycan::sim::encode_hull(*hull, digest);
  if (again.size() != size || std::memcmp(again.data(), data, size) != 0) std::abort();
  return 0;
}
