#pragma once
// A hash map from owned strings that is looked up with string_views, without a copy.
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace saycan::lm {

struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view text) const noexcept { return std::hash<std::string_view>{}(text); }
};

template <class Value> using StringMap = std::unordered_map<std::string, Value, StringHash, std::equal_to<>>;

}  // namespace saycan::lm
