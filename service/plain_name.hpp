// A name that is safe as a file name, a partition name and a certificate's common name alike:
// a robot id (it names the run log's file and the robot's partition) or an identity's name.
#pragma once

#include <string>

namespace saycan::service {

// What a plain name may be, for error messages.
inline constexpr const char* kPlainNameRule = "1 to 64 letters, digits, '-', '_' or '.' (not first)";

inline bool is_plain_name(const std::string& name) {
  return !name.empty() && name.size() <= 64 && name.front() != '.' &&
         name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.") ==
             std::string::npos;
}

}  // namespace saycan::service
