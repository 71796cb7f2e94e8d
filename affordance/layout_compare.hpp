// Comparing a file's feature layout with the one the running code expects. A model or a
// rollout file is only meaningful with the feature extraction that made it; the layout
// string (usually JSON naming the feature blocks and their sizes) is how a file says which.
// Two JSON layouts match when they are equal as JSON (whitespace and key order aside);
// anything else must match byte for byte.
#pragma once

#include <string>
#include <string_view>

namespace saycan::affordance {

// Empty when they match; otherwise what differs, e.g.
//   "at /state/objects/dim the file has 12, this build expects 14; the file lacks /goal/mass"
// (the first few differences, values shortened).
std::string describe_layout_difference(std::string_view file_layout, std::string_view expected_layout);

}  // namespace saycan::affordance
