// The body of `POST /api/robots/{robot}/instructions`, read strictly.
#pragma once

#include <string>

namespace saycan::dashboard {

struct InstructionBody {
  std::string text;
  std::string mode;    // "" for the service's default
  int step_limit = 0;  // 0 for the service's default
};

// {"text": "...", "mode": "...", "step_limit": N}, only "text" required. Throws
// std::invalid_argument saying what is wrong: not JSON, not an object, a key it does not
// know, a value of the wrong type, an empty text or one over the service's 1,000 bytes.
InstructionBody parse_instruction_body(const std::string& body);

}  // namespace saycan::dashboard
