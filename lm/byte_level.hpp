#pragma once
// GPT-2's byte-level alphabet: every byte is shown as one printable codepoint, so that a
// byte-level BPE vocabulary is a list of printable strings ("Ġthe" is " the"). Bytes that
// print as themselves (! to ~, ¡ to ¬, ® to ÿ) keep their value; the other 68 take U+0100 on,
// in byte order.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace saycan::lm {

char32_t byte_to_codepoint(std::uint8_t byte);
std::optional<std::uint8_t> codepoint_to_byte(char32_t cpt);

// Each byte of `bytes` as its codepoint, in UTF-8.
std::string byte_level_encode(std::string_view bytes);

}  // namespace saycan::lm
