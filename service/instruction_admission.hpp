// What an instruction from the wire must be to be queued, apart from the service's state (a
// resend, a full queue): a request id a status can be keyed by, a text the planner can read,
// a known mode and a step limit in range. Kept apart from the DDS handling so that every field
// a client controls can be fuzzed without a participant.
#pragma once

#include "service/messages.hpp"
#include "service/request_queue.hpp"

#include <string>

namespace saycan::service {

// Why a request id cannot be used, or "" when it can: at most kMaxRequestIdBytes of printable
// ASCII without spaces.
std::string request_id_problem(const std::string& id);

// The request to queue, its mode and step limit filled in from the defaults where the
// instruction leaves them (empty, 0). Throws std::invalid_argument naming what is wrong.
Request admitted_request(const Instruction& in, planner::Mode default_mode, int default_step_limit);

// The text a status may carry back: the instruction when a client can print it, else "".
std::string echoed_text(const std::string& text);

}  // namespace saycan::service
