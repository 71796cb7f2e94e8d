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

// The byte offset of the first invalid UTF-8 sequence (overlong forms, surrogates and code
// points past U+10FFFF are invalid), or npos when there is none.
std::size_t invalid_utf8_at(std::string_view text);

}  // namespace saycan::planner
