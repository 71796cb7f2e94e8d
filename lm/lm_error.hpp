#pragma once
// What the language model throws when a file is a valid GGUF but not a model it can run
// (architecture, hyperparameters, tensor shapes or types), or when a call asks for more
// than the model or the session can give (context overflow). GgufFile's own refusals stay
// GgufError.
#include <stdexcept>
#include <string>

namespace saycan::lm {

class LmError : public std::runtime_error {
 public:
  explicit LmError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace saycan::lm
