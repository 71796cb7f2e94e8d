#include "service/instruction_admission.hpp"

#include "base/utf8.hpp"
#include "planner/instruction.hpp"
#include "planner/mode.hpp"
#include "planner/step_limit.hpp"
#include "service/terminal_text.hpp"

#include <stdexcept>

namespace saycan::service {

std::string request_id_problem(const std::string& id) {
  if (id.size() > kMaxRequestIdBytes)
    return "the request id is " + std::to_string(id.size()) + " bytes long; at most " +
           std::to_string(kMaxRequestIdBytes) + " are accepted";
  for (const char c : id) {
    if (c <= ' ' || c > '~')
      return "the request id '" + terminal_text(id) + "' holds a character other than printable ASCII";
  }
  return "";
}

Request admitted_request(const Instruction& in, planner::Mode default_mode, int default_step_limit) {
  Request request{in.request_id, planner::checked_instruction(in.text), default_mode,
                  in.step_limit == 0 ? default_step_limit : in.step_limit};
  if (!in.mode.empty()) request.mode = planner::parse_mode(in.mode);
  if (in.step_limit < 0 || in.step_limit > planner::kMaxStepLimit) {
    throw std::invalid_argument("the step limit " + std::to_string(in.step_limit) + " is out of range (1 to " +
                                std::to_string(planner::kMaxStepLimit) + ", or 0 for the default)");
  }
  return request;
}

std::string echoed_text(const std::string& text) {
  const bool printable =
      text.size() <= planner::kMaxInstructionBytes && base::invalid_utf8_at(text) == std::string::npos;
  return printable ? text : "";
}

}  // namespace saycan::service
