// Sets (or unsets) an environment variable for a test's scope and puts back what was there,
// so that a test of a variable's effect does not leak it into the tests after it.
#pragma once

#include <cstdlib>
#include <optional>
#include <string>

namespace saycan::test {

class ScopedEnv {
 public:
  // No value: unset the variable for the scope.
  ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = old;
    if (value) ::setenv(name_.c_str(), value->c_str(), 1);
    else ::unsetenv(name_.c_str());
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_.c_str(), old_->c_str(), 1);
    else ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

}  // namespace saycan::test
