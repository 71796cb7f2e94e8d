// The random numbers behind initialisation, shuffling and factor starts. The standard
// library's engines are specified but its distributions are not (libstdc++ and libc++ give
// different normals for the same seed), so a seed would not name one model everywhere; these
// few lines are fully specified.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace saycan::affordance {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : state_(seed) {}

  // splitmix64: every seed, 0 included, starts a full-period stream.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  // In [0, 1), with the 53 high bits so that every value is exactly representable.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Below n, without the modulo bias that would favour small values for large n.
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t limit = n == 0 ? 0 : (~std::uint64_t{0} - n + 1) % n;
    for (;;) {
      const std::uint64_t r = next();
      if (r >= limit) return n == 0 ? 0 : r % n;
    }
  }

  // Box-Muller, one value per call: simpler than caching the pair, and initialisation is
  // nowhere near a hot path.
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

  template <class T> void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
  }

 private:
  std::uint64_t state_;
};

}  // namespace saycan::affordance
