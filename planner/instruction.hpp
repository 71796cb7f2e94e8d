// What the planner accepts as an instruction, checked before any step: some text, at most
// 1,000 bytes, valid UTF-8. It enters the prompt on one line, so runs of whitespace (line
// breaks included) become one space and the ends are trimmed.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace saycan::planner {

inline constexpr std::size_t kMaxInstructionBytes = 1000;

class InstructionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The instruction as the prompt writes it; throws InstructionError saying what is wrong.
std::string checked_instruction(std::string_view text);

}  // namespace saycan::planner
