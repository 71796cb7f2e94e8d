// Text from the wire made fit for a terminal. Any participant on the domain can publish any
// string, and a control character printed raw is a command to the terminal (ESC [ 2 J clears
// it, an OSC sequence retitles the window, a bidirectional override makes a line read
// otherwise than it is), so what a client prints of it is escaped first.
#pragma once

#include "service/messages.hpp"

#include <string>
#include <string_view>

namespace saycan::service {

// `text` with every control character escaped: C0 and DEL as \x1b, C1 and the bidirectional
// controls as \u009b, \u202e, and each byte of invalid UTF-8 as \xff. Printable text,
// multibyte UTF-8 included, stays as it is.
std::string terminal_text(std::string_view text);

// Every text of a message escaped so, in place: ServiceClient hands over no other, so that no
// command can print one raw, whether as text or as JSON.
void escape_for_terminal(Status& status);
void escape_for_terminal(ScoreTable& table);
void escape_for_terminal(SkillList& skills);
void escape_for_terminal(World& world);

}  // namespace saycan::service
