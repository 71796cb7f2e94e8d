#pragma once
// Float buffers aligned to 64 bytes (an AVX-512 vector). Eigen's vectorised loops handle a
// row's unaligned head with scalar iterations, and the scalar and the vector exp differ in the
// last bit; in aligned buffers a row of a given shape splits the same way wherever it is
// allocated, so the same input gives the same bits in every session.
#include <cstddef>
#include <new>
#include <vector>

namespace saycan::lm {

template <class T> struct AlignedAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};

  AlignedAllocator() = default;
  template <class U> AlignedAllocator(const AlignedAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, kAlignment); }

  template <class U> bool operator==(const AlignedAllocator<U>&) const noexcept { return true; }
};

using FloatBuffer = std::vector<float, AlignedAllocator<float>>;

}  // namespace saycan::lm
