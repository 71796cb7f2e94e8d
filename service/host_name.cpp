#include "service/host_name.hpp"

#include <unistd.h>

namespace saycan::service {

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

}  // namespace saycan::service
