#include "cli/option.hpp"

#include <algorithm>
#include <sstream>

namespace saycan::cli {
namespace {

std::string head(const Option& o) { return "  --" + o.name + (o.value.empty() ? "" : " " + o.value); }

}  // namespace

Options join(std::initializer_list<Options> groups) {
  Options out;
  for (const auto& g : groups) out.insert(out.end(), g.begin(), g.end());
  return out;
}

std::string options_help(const Options& options) {
  std::size_t column = 0;
  for (const auto& o : options) column = std::max(column, head(o).size() + 2);
  const std::size_t width = std::max(kHelpWidth, column + 40);  // a long head still leaves room to read
  std::string out;
  for (const auto& o : options) {
    std::string line = head(o);
    line.resize(column, ' ');
    std::istringstream words(o.help);
    bool first = true;
    for (std::string word; words >> word; first = false) {
      if (!first && line.size() + 1 + word.size() > width) {
        out += line + "\n";
        line = std::string(column, ' ');
      } else if (!first) {
        line += ' ';
      }
      line += word;
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace saycan::cli
