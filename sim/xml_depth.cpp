#include "sim/xml_depth.hpp"

#include <algorithm>

namespace saycan::sim {
namespace {

// The position just past `end` from `from` on, or the end of the text.
std::size_t past(std::string_view xml, std::size_t from, std::string_view end) {
  const std::size_t at = xml.find(end, from);
  return at == std::string_view::npos ? xml.size() : at + end.size();
}

}  // namespace

std::size_t xml_nesting_depth(std::string_view xml, std::size_t limit) {
  std::size_t depth = 0, deepest = 0;
  std::size_t i = xml.find('<');
  while (i < xml.size()) {
    const std::string_view rest = xml.substr(i);
    if (rest.starts_with("<!--")) {
      i = past(xml, i + 4, "-->");
    } else if (rest.starts_with("<![CDATA[")) {
      i = past(xml, i + 9, "]]>");
    } else if (rest.starts_with("<?")) {
      i = past(xml, i + 2, "?>");
    } else if (rest.starts_with("<!")) {
      i = past(xml, i + 2, ">");
    } else if (rest.starts_with("</")) {
      if (depth > 0) --depth;
      i = past(xml, i + 2, ">");
    } else {
      // A start tag: up to its '>' outside quotes; "/>" closes it at once.
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < xml.size(); ++j) {
        const char c = xml[j];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      // An empty element is as deep as one with content; only it adds no level around the next.
      const bool empty_element = j < xml.size() && xml[j - 1] == '/';
      deepest = std::max(deepest, depth + 1);
      if (deepest > limit) return limit + 1;
      if (!empty_element) ++depth;
      i = j + 1;
    }
    i = xml.find('<', i);
  }
  return deepest;
}

}  // namespace saycan::sim
