#pragma once
// UTF-8 as llama.cpp's tokenizers read it. Decoding never fails: a byte that does not start
// a complete sequence becomes U+FFFD and decoding goes on at the next byte. Like llama.cpp it
// checks only lead and continuation bits, so overlong forms and surrogates decode to what
// their bits say.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::lm {

inline constexpr char32_t kReplacementCharacter = 0xFFFD;

// Bytes of the sequence this lead byte starts, from its high bits alone (1 for a stray
// continuation byte); the text may hold fewer.
std::size_t utf8_sequence_length(char lead);

// Decodes one codepoint at `offset` and moves past it.
char32_t decode_utf8(std::string_view text, std::size_t& offset);
std::vector<char32_t> decode_utf8(std::string_view text);

void append_utf8(std::string& out, char32_t cpt);

// The text with its ASCII letters in lower case and every other byte as it was: names and
// words compared without case, whatever else the text holds.
std::string ascii_lower_case(std::string_view text);

}  // namespace saycan::lm
