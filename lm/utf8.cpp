#include "lm/utf8.hpp"

namespace saycan::lm {

namespace {

constexpr char32_t kMaxCodepoint = 0x10FFFF;

bool is_continuation(std::string_view text, std::size_t at) {
  return at < text.size() && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80;
}

}  // namespace

std::size_t utf8_sequence_length(char lead) {
  static constexpr std::size_t kByHighNibble[16] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 3, 4};
  return kByHighNibble[static_cast<unsigned char>(lead) >> 4];
}

char32_t decode_utf8(std::string_view text, std::size_t& offset) {
  const auto byte = [&](std::size_t i) { return static_cast<char32_t>(static_cast<unsigned char>(text[offset + i])); };
  const char32_t lead = byte(0);
  std::size_t length = 0;
  char32_t cpt = 0;
  if (lead < 0x80) {
    length = 1;
    cpt = lead;
  } else if ((lead & 0xE0) == 0xC0) {
    length = 2;
    cpt = lead & 0x1F;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3;
    cpt = lead & 0x0F;
  } else if ((lead & 0xF8) == 0xF0) {
    length = 4;
    cpt = lead & 0x07;
  }
  bool complete = length != 0;
  for (std::size_t i = 1; complete && i < length; ++i) {
    complete = is_continuation(text, offset + i);
    if (complete) cpt = (cpt << 6) | (byte(i) & 0x3F);
  }
  // Four bytes can spell more than U+10FFFF (F4 90 80 80 on), which llama.cpp cannot encode
  // again: it throws out of llama_tokenize there. Such a lead is one invalid byte here.
  if (!complete || cpt > kMaxCodepoint) {
    offset += 1;
    return kReplacementCharacter;
  }
  offset += length;
  return cpt;
}

std::vector<char32_t> decode_utf8(std::string_view text) {
  std::vector<char32_t> cpts;
  cpts.reserve(text.size());
  std::size_t offset = 0;
  while (offset < text.size()) cpts.push_back(decode_utf8(text, offset));
  return cpts;
}

void append_utf8(std::string& out, char32_t cpt) {
  if (cpt < 0x80) {
    out += static_cast<char>(cpt);
  } else if (cpt < 0x800) {
    out += static_cast<char>(0xC0 | (cpt >> 6));
    out += static_cast<char>(0x80 | (cpt & 0x3F));
  } else if (cpt < 0x10000) {
    out += static_cast<char>(0xE0 | (cpt >> 12));
    out += static_cast<char>(0x80 | ((cpt >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cpt & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cpt >> 18));
    out += static_cast<char>(0x80 | ((cpt >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cpt >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cpt & 0x3F));
  }
}

std::string ascii_lower_case(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

}  // namespace saycan::lm
