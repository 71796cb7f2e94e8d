// Failures of the Cyclone DDS C API as exceptions that say which call failed and why.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace saycan::service::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Returns `rc` when the call succeeded (rc >= 0); throws "WHAT: dds reason" otherwise.
inline dds_return_t check(dds_return_t rc, std::string_view what) {
  if (rc < 0) throw DdsError(std::string(what) + ": " + dds_strretcode(rc));
  return rc;
}

}  // namespace saycan::service::dds
