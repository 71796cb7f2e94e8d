#include "planner/instruction.hpp"

#include "base/utf8.hpp"

namespace saycan::planner {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

std::string checked_instruction(std::string_view text) {
  if (text.size() > kMaxInstructionBytes) {
    throw InstructionError("the instruction is " + std::to_string(text.size()) + " bytes long; at most " +
                           std::to_string(kMaxInstructionBytes) + " are accepted");
  }
  if (const auto at = base::invalid_utf8_at(text); at != std::string_view::npos) {
    throw InstructionError("the instruction is not valid UTF-8 (byte " + std::to_string(at) + ")");
  }
  std::string out;
  for (const char c : text) {
    if (!is_space(c)) out += c;
    else if (!out.empty() && out.back() != ' ') out += ' ';
  }
  if (!out.empty() && out.back() == ' ') out.pop_back();
  if (out.empty()) throw InstructionError("the instruction is empty");
  return out;
}

}  // namespace saycan::planner
