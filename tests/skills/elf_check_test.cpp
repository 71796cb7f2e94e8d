// A plugin file is checked before dlopen maps it: every truncated copy of the real plugin (30
// cut points, of which 24 raised SIGBUS inside dlopen) is refused with a reason, and so is a
// file that is not a shared library of this machine.
#include "skills/elf_check.hpp"
#include "skills/plugin_loader.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

using namespace saycan;
using saycan::test::shipped_scene;
using saycan::test::TempDir;

namespace {

const std::filesystem::path kWipeTable = std::filesystem::path(SAYCAN_PLUGIN_DIR) / "wipe_table.so";

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(ElfCheck, TheRealPluginPasses) { EXPECT_EQ(skills::elf_problem(kWipeTable), std::nullopt); }

TEST(ElfCheck, EveryTruncatedCopyOfTheRealPluginIsRefusedBeforeDlopen) {
  const std::string whole = bytes_of(kWipeTable);
  ASSERT_GT(whole.size(), 4096u);
  TempDir dir;
  for (int cut = 1; cut <= 30; ++cut) {
    const std::size_t size = whole.size() * static_cast<std::size_t>(cut) / 31;
    const auto file = dir.write("cut_" + std::to_string(cut) + ".so", whole.substr(0, size));
    skills::SkillRegistry registry;
    try {
      skills::load_plugin(file, registry, shipped_scene());
      ADD_FAILURE() << "loaded a copy cut at byte " << size;
    } catch (const skills::PluginError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file.string() + ": cannot be loaded: "), std::string::npos) << what;
      EXPECT_NE(what.find("outside the file"), std::string::npos) << what;
    }
    EXPECT_EQ(registry.size(), 0u);
  }
}

TEST(ElfCheck, FilesThatAreNoSharedLibraryOfThisMachineAreRefused) {
  TempDir dir;
  EXPECT_EQ(skills::elf_problem(dir.write("text.so", "hello, this is not a library")), "not an ELF file");
  std::string header = bytes_of(kWipeTable).substr(0, 4096);
  header[16] = 2;  // e_type: ET_EXEC
  EXPECT_NE(skills::elf_problem(dir.write("exec.so", header))->find("not a shared library"), std::string::npos);
  header[16] = 3;
  header[18] = 40;  // e_machine: ARM
  EXPECT_NE(skills::elf_problem(dir.write("arm.so", header))->find("built for another machine"), std::string::npos);
  EXPECT_NE(skills::elf_problem("/dev/zero")->find("not a regular file"), std::string::npos);
}

}  // namespace
