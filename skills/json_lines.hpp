// Where each value of a JSON text starts, by line. nlohmann::json keeps no positions, and an
// error in a hand-written file (a skill manifest) must name the line a person has to fix.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <string_view>

namespace saycan::skills {

class JsonLines {
 public:
  // `text` must be valid JSON: parse it first, since that error carries its own position.
  explicit JsonLines(const std::string& text);

  // The line (from 1) where the value at `where` starts; 1 when there is no such value.
  int line(const nlohmann::json::json_pointer& where) const;

  // The line of the byte at `offset` in `text`.
  static int line_at(std::string_view text, std::size_t offset);

 private:
  std::map<std::string, int> lines_;  // JSON pointer -> line
};

}  // namespace saycan::skills
