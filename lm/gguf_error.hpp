#pragma once
// The one exception the GGUF reader throws: every refusal of a file (truncated, oversized,
// hostile, or simply not what the caller asked for) says what was wrong and where.
#include <stdexcept>
#include <string>

namespace saycan::lm {

class GgufError : public std::runtime_error {
 public:
  explicit GgufError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace saycan::lm
