#include "skills/elf_check.hpp"

#include "sim/regular_file.hpp"

#include <elf.h>

#include <cstring>
#include <vector>

namespace saycan::skills {
namespace {

#if defined(__x86_64__)
constexpr Elf64_Half kHostMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr Elf64_Half kHostMachine = EM_AARCH64;
#else
#error "elf_check.cpp knows the ELF machine of x86-64 and AArch64 only"
#endif

// [offset, offset + size) within `file_size`, without overflowing.
bool within(std::uint64_t offset, std::uint64_t size, std::uint64_t file_size) {
  return offset <= file_size && size <= file_size - offset;
}

template <class T> T read_at(const std::vector<std::uint8_t>& bytes, std::uint64_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);
  return value;
}

}  // namespace

std::optional<std::string> elf_problem(const std::filesystem::path& file) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = sim::RegularFile(file, "a plugin").read_all_bytes(kMaxPluginBytes);
  } catch (const sim::FileReadError& e) {
    return e.reason();
  }
  const std::uint64_t size = bytes.size();
  if (size < sizeof(Elf64_Ehdr) || std::memcmp(bytes.data(), ELFMAG, SELFMAG) != 0) return "not an ELF file";
  const auto header = read_at<Elf64_Ehdr>(bytes, 0);
  if (header.e_ident[EI_CLASS] != ELFCLASS64) return "not a 64-bit ELF file";
  if (header.e_ident[EI_DATA] != ELFDATA2LSB) return "not a little-endian ELF file";
  if (header.e_machine != kHostMachine)
    return "built for another machine (ELF machine " + std::to_string(header.e_machine) + ")";
  if (header.e_type != ET_DYN) return "not a shared library (ELF type " + std::to_string(header.e_type) + ")";

  if (header.e_phnum == 0 || header.e_phentsize != sizeof(Elf64_Phdr) ||
      !within(header.e_phoff, std::uint64_t{header.e_phnum} * sizeof(Elf64_Phdr), size)) {
    return "its program headers lie outside the file (truncated or damaged)";
  }
  for (std::uint64_t i = 0; i < header.e_phnum; ++i) {
    const auto segment = read_at<Elf64_Phdr>(bytes, header.e_phoff + i * sizeof(Elf64_Phdr));
    if ((segment.p_type == PT_LOAD || segment.p_type == PT_DYNAMIC) &&
        !within(segment.p_offset, segment.p_filesz, size)) {
      return "segment " + std::to_string(i) + " (up to byte " + std::to_string(segment.p_offset + segment.p_filesz) +
             ") lies outside the file of " + std::to_string(size) + " bytes (truncated or damaged)";
    }
  }
  if (header.e_shoff == 0) return std::nullopt;  // section headers are optional for loading
  if (header.e_shentsize != sizeof(Elf64_Shdr) ||
      !within(header.e_shoff, std::uint64_t{header.e_shnum} * sizeof(Elf64_Shdr), size)) {
    return "its section headers lie outside the file (truncated or damaged)";
  }
  for (std::uint64_t i = 0; i < header.e_shnum; ++i) {
    const auto section = read_at<Elf64_Shdr>(bytes, header.e_shoff + i * sizeof(Elf64_Shdr));
    if (section.sh_type != SHT_NOBITS && !within(section.sh_offset, section.sh_size, size)) {
      return "section " + std::to_string(i) + " lies outside the file (truncated or damaged)";
    }
  }
  return std::nullopt;
}

}  // namespace saycan::skills
