// Errors of the affordance data and model files: what is wrong, with the file's path first,
// so that a command can print e.what() as its one-line reason.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace saycan::affordance {

class AffordanceFileError : public std::runtime_error {
 public:
  AffordanceFileError(const std::filesystem::path& path, const std::string& reason)
      : std::runtime_error(path.string() + ": " + reason), path_(path), reason_(reason) {}
  const std::filesystem::path& path() const { return path_; }
  const std::string& reason() const { return reason_; }  // the message without the path

 private:
  std::filesystem::path path_;
  std::string reason_;
};

// A .uvfa model file that cannot be used (model_file.hpp).
class ModelFileError : public AffordanceFileError {
 public:
  using AffordanceFileError::AffordanceFileError;
};

// A rollout data file that cannot be read or written (rollout_file.hpp).
class RolloutFileError : public AffordanceFileError {
 public:
  using AffordanceFileError::AffordanceFileError;
};

}  // namespace saycan::affordance
