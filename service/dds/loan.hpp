// Samples taken from a reader on loan: DDS lends its own buffers (no copy) and gets them back,
// with whatever they own, when the loan ends, even when handling a sample throws.
#pragma once

#include "service/dds/error.hpp"

#include <dds/dds.h>

#include <array>
#include <cstddef>

namespace saycan::service::dds {

template <class Sample, std::size_t Capacity = 32> class Loan {
 public:
  // Takes up to Capacity samples (removing them from the reader's history).
  explicit Loan(dds_entity_t reader) : reader_(reader) {
    buffers_.fill(nullptr);
    count_ = static_cast<std::size_t>(
        check(dds_take(reader, buffers_.data(), infos_.data(), Capacity, Capacity), "cannot take samples"));
  }
  ~Loan() {
    if (count_ > 0) dds_return_loan(reader_, buffers_.data(), static_cast<int32_t>(count_));
  }
  Loan(const Loan&) = delete;
  Loan& operator=(const Loan&) = delete;

  std::size_t size() const { return count_; }
  // Only a sample whose info says valid_data carries data; the others announce that an
  // instance was disposed or lost its writers.
  const dds_sample_info_t& info(std::size_t i) const { return infos_[i]; }
  const Sample& sample(std::size_t i) const { return *static_cast<const Sample*>(buffers_[i]); }

  static constexpr std::size_t capacity() { return Capacity; }

 private:
  dds_entity_t reader_;
  std::array<void*, Capacity> buffers_;
  std::array<dds_sample_info_t, Capacity> infos_{};
  std::size_t count_ = 0;
};

}  // namespace saycan::service::dds
