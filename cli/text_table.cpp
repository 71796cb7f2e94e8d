#include "cli/text_table.hpp"

#include "planner/step_text.hpp"

#include <algorithm>

namespace saycan::cli {

std::string aligned_columns(const std::vector<std::string>& headings,
                            const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& h : headings) widths.push_back(planner::display_width(h));
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size() && c < widths.size(); ++c)
      widths[c] = std::max(widths[c], planner::display_width(row[c]));
  }
  std::string out;
  const auto add_row = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      out += row[c];
      if (c + 1 < row.size()) out += std::string(widths[c] - planner::display_width(row[c]) + 2, ' ');
    }
    out += "\n";
  };
  add_row(headings);
  for (const auto& row : rows) add_row(row);
  return out;
}

}  // namespace saycan::cli
