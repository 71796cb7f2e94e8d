#include "service/terminal_text.hpp"

#include "base/utf8.hpp"

#include <cstdio>
#include <map>
#include <optional>
#include <type_traits>

namespace saycan::service {
namespace {

std::size_t sequence_length(unsigned char lead) {
  if ((lead & 0xE0) == 0xC0) return 2;
  if ((lead & 0xF0) == 0xE0) return 3;
  if ((lead & 0xF8) == 0xF0) return 4;
  return 0;
}

// Code points a terminal acts on rather than shows: C1, and the bidirectional embeddings,
// overrides and isolates (U+200E, U+200F, U+202A..U+202E, U+2066..U+2069).
bool is_control(char32_t c) {
  return (c >= 0x80 && c <= 0x9F) || c == 0x200E || c == 0x200F || (c >= 0x202A && c <= 0x202E) ||
         (c >= 0x2066 && c <= 0x2069);
}

std::string escaped(const char* format, unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

std::string terminal_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x80) {
      if (lead < 0x20 || lead == 0x7F) out += escaped("\\x%02x", lead);
      else out += static_cast<char>(lead);
      ++i;
      continue;
    }
    const std::size_t length = sequence_length(lead);
    const auto sequence = text.substr(i, length);
    if (length == 0 || sequence.size() < length || base::invalid_utf8_at(sequence) != std::string_view::npos) {
      out += escaped("\\x%02x", lead);
      ++i;
      continue;
    }
    char32_t code = lead & (0xFF >> (length + 1));
    for (std::size_t k = 1; k < length; ++k) code = (code << 6) | (static_cast<unsigned char>(sequence[k]) & 0x3F);
    if (is_control(code)) out += escaped("\\u%04x", static_cast<unsigned>(code));
    else out += sequence;
    i += length;
  }
  return out;
}

namespace {

void escape(std::string& text) { text = terminal_text(text); }

void escape(std::optional<std::string>& text) {
  if (text) escape(*text);
}

// A map's keys are escaped too, so its entries are rebuilt.
template <class Value> void escape(std::map<std::string, Value>& entries) {
  std::map<std::string, Value> out;
  for (auto& [key, value] : entries) {
    Value v = std::move(value);
    if constexpr (std::is_same_v<Value, std::string>) escape(v);
    out.emplace(terminal_text(key), std::move(v));
  }
  entries = std::move(out);
}

}  // namespace

void escape_for_terminal(Status& status) {
  escape(status.request_id);
  escape(status.robot_id);
  escape(status.message);
  escape(status.instruction);
}

void escape_for_terminal(ScoreTable& table) {
  escape(table.request_id);
  escape(table.robot_id);
  escape(table.step.chosen);
  escape(table.step.reason);
  for (auto& row : table.step.rows) escape(row.skill);
}

void escape_for_terminal(SkillList& skills) {
  escape(skills.robot_id);
  for (auto& s : skills.skills) {
    escape(s.text);
    escape(s.family);
    escape(s.origin);
  }
}

void escape_for_terminal(World& world) {
  escape(world.robot_id);
  escape(world.state.robot_at);
  escape(world.state.holding);
  escape(world.state.objects);
  escape(world.state.drawers_open);
}

}  // namespace saycan::service
