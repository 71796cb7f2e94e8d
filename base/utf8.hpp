// Whether bytes are valid UTF-8. Instructions from the wire must be, and so must an XML file
// before TinyXML reads it: its UTF-8 mode steps over a multi-byte character by the length its
// lead byte claims, so an invalid lead byte near the end makes it read past the text.
#pragma once

#include <cstddef>
#include <string_view>

namespace saycan::base {

// The byte offset of the first invalid UTF-8 sequence (overlong forms, surrogates and code
// points past U+10FFFF are invalid), or npos when there is none.
std::size_t invalid_utf8_at(std::string_view text);

}  // namespace saycan::base
