// Request ids: random (version 4) UUIDs, "1b4e28ba-2fa1-41d2-883f-0016d3cca427".
#pragma once

#include <string>

namespace saycan::service {

std::string new_request_id();

}  // namespace saycan::service
