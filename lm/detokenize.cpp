#include "lm/detokenize.hpp"

#include <charconv>
#include <cstdint>

#include "lm/byte_level.hpp"
#include "lm/utf8.hpp"

namespace saycan::lm {

namespace {

constexpr std::string_view kEscapedSpace = "\xE2\x96\x81";  // U+2581, SentencePiece's space

std::string unescape_spaces(std::string_view text) {
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    if (text.substr(at, kEscapedSpace.size()) == kEscapedSpace) {
      out += ' ';
      at += kEscapedSpace.size();
    } else {
      out += text[at++];
    }
  }
  return out;
}

// llama.cpp's llama_decode_text: a character outside the byte alphabet is kept, marked.
std::string byte_level_decode(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    const char32_t cpt = decode_utf8(text, at);
    if (const auto byte = codepoint_to_byte(cpt)) {
      out += static_cast<char>(*byte);
      continue;
    }
    std::string utf8;
    append_utf8(utf8, cpt);
    out += "[UNK_BYTE_0x";
    for (const char c : utf8) {
      out += kHex[static_cast<unsigned char>(c) >> 4];
      out += kHex[static_cast<unsigned char>(c) & 15];
    }
    out += std::string(text) + "]";
  }
  return out;
}

// <0xNN> -> the byte NN (0 if the text is not of that form, as strtol would give).
char byte_of_byte_token(std::string_view text) {
  unsigned value = 0;
  if (text.size() >= 5) std::from_chars(text.data() + 3, text.data() + 5, value, 16);
  return static_cast<char>(value);
}

}  // namespace

std::string token_piece(const Vocabulary& vocabulary, Token id, bool byte_level) {
  const std::uint32_t attributes = vocabulary.attributes(id);
  const std::string& text = vocabulary.text(id);
  if (attributes & (kAttrControl | kAttrUnknown)) return {};
  if (attributes & kAttrUserDefined) return text;
  if (attributes & kAttrNormal) return byte_level ? byte_level_decode(text) : unescape_spaces(text);
  if (attributes & kAttrByte) return std::string(1, byte_of_byte_token(text));
  return {};
}

// Three passes over the bytes, in place, exactly as llama.cpp's detokenizer makes them.
void clean_up_tokenization_spaces(std::string& text) {
  if (text.empty()) return;
  std::size_t n = text.size();
  std::size_t total = 1;
  // " ?", " !", " .", " ,": drop the space.
  for (std::size_t i = 1; i < n; ++i) {
    const char x = text[i];
    if (text[i - 1] == ' ' && (x == '?' || x == '!' || x == '.' || x == ',')) --total;
    text[total++] = x;
  }
  // " ' ": drop both spaces.
  n = total;
  total = 1;
  for (std::size_t i = 1; i < n; ++i) {
    const char x = text[i];
    if (x == '\'' && i + 1 < n && text[i - 1] == ' ' && text[i + 1] == ' ') {
      --total;
      text[++i] = '\0';
    }
    text[total++] = x;
  }
  // " 's", " 'm", " 're", " 've": drop the space (not before 't, 'd, 'll).
  n = total;
  total = 1;
  for (std::size_t i = 1; i < n; ++i) {
    const char x = text[i];
    if (text[i - 1] == ' ' && x == '\'' && i + 1 < n) {
      const char x1 = text[i + 1];
      const bool two = i + 2 < n;
      if (x1 == 's' || x1 == 'm' || (two && ((x1 == 'r' && text[i + 2] == 'e') || (x1 == 'v' && text[i + 2] == 'e')))) {
        --total;
      }
    }
    text[total++] = x;
  }
  text.resize(total);
}

}  // namespace saycan::lm
