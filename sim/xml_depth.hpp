// How deeply the elements of an XML text nest, found by a scan that recurses into nothing.
// The URDF parser (TinyXML under urdfdom) recurses once per level, and a file nested 50,000
// deep overflows the stack inside it; the scan runs first, so that such a file is refused.
#pragma once

#include <cstddef>
#include <string_view>

namespace saycan::sim {

// The deepest nesting of elements, counting the root as 1; the scan stops as soon as it
// passes `limit` and returns limit + 1. Comments, CDATA, processing instructions and
// declarations are skipped, and a '>' inside a quoted attribute value ends no tag. On a text
// that is not well-formed the count is an estimate, never below the depth the parser meets.
std::size_t xml_nesting_depth(std::string_view xml, std::size_t limit);

}  // namespace saycan::sim
