#pragma once
// The keys (after RoPE) and values of every layer for the tokens a session holds, one row of
// n_embd_kv floats per cache slot, and each slot's position. A slot is not a position:
// candidate tokens evaluated together sit in slots after the prompt whatever their positions.
// A sliding-window layer masks keys by position. Storage grows on demand
// and is kept when the cache is cut back, so a session that scores after its prompt again and
// again allocates nothing.
#include <cstddef>
#include <vector>

namespace saycan::lm {

class KvCache {
 public:
  KvCache(std::size_t n_layer, std::size_t n_embd_kv) : n_embd_kv_(n_embd_kv), keys_(n_layer), values_(n_layer) {}

  std::size_t size() const { return size_; }
  std::size_t n_embd_kv() const { return n_embd_kv_; }

  // Grows to `slots` (new slots are for the caller to fill) or drops the slots past it.
  void resize(std::size_t slots) {
    if (slots * n_embd_kv_ > (keys_.empty() ? 0 : keys_[0].size())) {
      for (auto& k : keys_) k.resize(slots * n_embd_kv_);
      for (auto& v : values_) v.resize(slots * n_embd_kv_);
    }
    if (slots > positions_.size()) positions_.resize(slots);
    size_ = slots;
  }

  float* keys(std::size_t layer) { return keys_[layer].data(); }
  float* values(std::size_t layer) { return values_[layer].data(); }
  std::size_t* positions() { return positions_.data(); }

 private:
  std::size_t n_embd_kv_;
  std::size_t size_ = 0;
  std::vector<std::vector<float>> keys_;
  std::vector<std::vector<float>> values_;
  std::vector<std::size_t> positions_;
};

}  // namespace saycan::lm
