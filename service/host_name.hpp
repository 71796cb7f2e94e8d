// This machine's host name, as a service names itself to others (its DDS announcement, the
// log directory's lock file).
#pragma once

#include <string>

namespace saycan::service {

// gethostname(), or "unknown" when it fails.
std::string host_name();

}  // namespace saycan::service
