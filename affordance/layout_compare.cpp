#include "affordance/layout_compare.hpp"

#include "sim/json_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <vector>

namespace saycan::affordance {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxDifferences = 3;

std::string shorten(std::string s, std::size_t max = 60) {
  if (s.size() > max) s = s.substr(0, max - 3) + "...";
  return s;
}

std::string pointer(const std::string& p) { return p.empty() ? "/" : p; }

std::string escape_key(const std::string& key) {  // JSON Pointer, RFC 6901
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

void diff(const json& file, const json& expected, const std::string& at, std::vector<std::string>& out) {
  if (out.size() >= kMaxDifferences || file == expected) return;
  if (file.is_object() && expected.is_object()) {
    for (const auto& [key, value] : file.items()) {
      const std::string p = at + "/" + escape_key(key);
      if (!expected.contains(key)) out.push_back("the file has " + p + ", this build does not");
      else diff(value, expected.at(key), p, out);
      if (out.size() >= kMaxDifferences) return;
    }
    for (const auto& [key, value] : expected.items())
      if (!file.contains(key)) {
        out.push_back("the file lacks " + at + "/" + escape_key(key));
        if (out.size() >= kMaxDifferences) return;
      }
    return;
  }
  if (file.is_array() && expected.is_array()) {
    if (file.size() != expected.size())
      out.push_back("at " + pointer(at) + " the file has " + std::to_string(file.size()) +
                    " entries, this build expects " + std::to_string(expected.size()));
    for (std::size_t i = 0; i < std::min(file.size(), expected.size()); ++i)
      diff(file[i], expected[i], at + "/" + std::to_string(i), out);
    return;
  }
  out.push_back("at " + pointer(at) + " the file has " + shorten(file.dump()) + ", this build expects " +
                shorten(expected.dump()));
}

std::string excerpt(std::string_view s, std::size_t at) {
  if (s.empty()) return "nothing";
  const std::size_t from = at > 20 ? at - 20 : 0;
  std::string e;  // built by appends: GCC 12 warns falsely (-Wrestrict) on "\"" + string
  e += '"';
  e += s.substr(from, 40);
  e += '"';
  return e;
}

}  // namespace

std::string describe_layout_difference(std::string_view file_layout, std::string_view expected_layout) {
  // Within the depth limit: comparing and printing a layout recurse through it.
  const auto file = sim::try_parse_json(file_layout), expected = sim::try_parse_json(expected_layout);
  if (file && expected) {
    std::vector<std::string> differences;
    diff(*file, *expected, "", differences);
    std::string out;
    for (const auto& d : differences) out += (out.empty() ? "" : "; ") + d;
    return out;
  }
  if (file_layout == expected_layout) return {};
  const auto [a, b] =
      std::mismatch(file_layout.begin(), file_layout.end(), expected_layout.begin(), expected_layout.end());
  const auto at = static_cast<std::size_t>(a - file_layout.begin());
  (void)b;
  return "the layouts first differ at character " + std::to_string(at) + ": the file has " + excerpt(file_layout, at) +
         ", this build expects " + excerpt(expected_layout, at);
}

}  // namespace saycan::affordance
