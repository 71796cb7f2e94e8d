// What dlopen would trip over in a plugin file, found by reading it first. dlopen maps the
// file's segments as its headers say; a truncated copy of a real plugin maps pages past the
// end of the file, and touching them raises SIGBUS inside dlopen (24 of 30 cut points did).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace saycan::skills {

// A plugin file holds at most this; the example plugin is a few hundred kilobytes.
inline constexpr std::uint64_t kMaxPluginBytes = std::uint64_t{256} << 20;

// Why the file is not a shared library that this process could load, or none: not a regular
// file or too big, not ELF, another class, byte order or machine, not a shared object, or a
// program header, segment, section header or section that lies outside the file.
std::optional<std::string> elf_problem(const std::filesystem::path& file);

}  // namespace saycan::skills
