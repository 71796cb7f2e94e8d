// Text put into the HTML and SVG that the report and the dashboard draw.
#pragma once

#include <string>

namespace saycan::planner {

// `text` with &, <, > and " escaped, safe inside an element or a quoted attribute.
std::string html_escaped(const std::string& text);
// `value` with `decimals` digits after the point ("0.331").
std::string fixed(double value, int decimals);

}  // namespace saycan::planner
