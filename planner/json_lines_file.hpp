// Files of JSON lines (the instruction benchmark, held-out dialogues): one JSON value a line,
// blank lines skipped, read within a size cap (sim/regular_file.hpp) and the JSON depth limit.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace saycan::planner {

// A file of JSON lines holds at most this; the shipped ones are a few hundred kilobytes.
inline constexpr std::uint64_t kMaxJsonLinesBytes = std::uint64_t{64} << 20;

// Calls `each` with every line's value, its number (from 1) and "FILE:LINE" for its errors.
// Throws BenchmarkError "FILE: ..." when the file cannot be read or is too big, and
// "FILE:LINE: invalid JSON ..." for a line that is not JSON or nests too deeply.
void for_each_json_line(
    const std::filesystem::path& file, std::string_view what,
    const std::function<void(const nlohmann::json& value, int line, const std::string& where)>& each);

}  // namespace saycan::planner
