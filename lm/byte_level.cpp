#include "lm/byte_level.hpp"

#include <array>

#include "lm/utf8.hpp"

namespace saycan::lm {

namespace {

bool prints_as_itself(unsigned b) { return (b >= 0x21 && b <= 0x7E) || (b >= 0xA1 && b <= 0xAC) || (b >= 0xAE); }

constexpr char32_t kFirstRemapped = 0x100;
constexpr char32_t kEnd = kFirstRemapped + 68;  // one past the last codepoint in use

struct Alphabet {
  std::array<char32_t, 256> codepoint{};
  std::array<std::string, 256> utf8;
  std::array<std::optional<std::uint8_t>, kEnd> byte;

  Alphabet() {
    char32_t next = kFirstRemapped;
    for (unsigned b = 0; b < 256; ++b) {
      codepoint[b] = prints_as_itself(b) ? b : next++;
      append_utf8(utf8[b], codepoint[b]);
      byte[codepoint[b]] = static_cast<std::uint8_t>(b);
    }
  }
};

const Alphabet& alphabet() {
  static const Alphabet kAlphabet;
  return kAlphabet;
}

}  // namespace

char32_t byte_to_codepoint(std::uint8_t byte) { return alphabet().codepoint[byte]; }

std::optional<std::uint8_t> codepoint_to_byte(char32_t cpt) { return cpt < kEnd ? alphabet().byte[cpt] : std::nullopt; }

std::string byte_level_encode(std::string_view bytes) {
  const Alphabet& a = alphabet();
  std::string out;
  out.reserve(bytes.size() * 2);
  for (const char c : bytes) out += a.utf8[static_cast<unsigned char>(c)];
  return out;
}

}  // namespace saycan::lm
