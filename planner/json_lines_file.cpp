#include "planner/json_lines_file.hpp"

#include "planner/benchmark_error.hpp"
#include "sim/json_reader.hpp"
#include "sim/regular_file.hpp"

#include <algorithm>

namespace saycan::planner {
void for_each_json_line(
    const std::filesystem::path& file, std::string_view what,
    const std::function<void(const nlohmann::json& value, int line, const std::string& where)>& each) {
  std::string content;
  try {
    content = sim::read_regular_file(file, kMaxJsonLinesBytes, what);
  } catch (const sim::FileReadError& e) {
    throw BenchmarkError(e.what());
  }
  std::size_t start = 0;
  for (int line = 1; start < content.size(); ++line) {
    const std::size_t end = std::min(content.find('\n', start), content.size());
    const std::string_view text = std::string_view(content).substr(start, end - start);
    start = end + 1;
    if (text.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::string where = file.string() + ":" + std::to_string(line);
    nlohmann::json value;
    try {
      value = sim::parse_json(text);
    } catch (const sim::NotJsonError& e) {
      throw BenchmarkError(where + ": invalid JSON" + (e.byte ? " at column " + std::to_string(*e.byte) : "") + ": " +
                           e.what());
    }
    each(value, line, where);
  }
}

}  // namespace saycan::planner
