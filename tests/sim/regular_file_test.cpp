// Every file saycan reads is a regular file within a cap: a FIFO, a device or a directory is
// refused at once with what it is, and a file over the cap with the limit, both naming the file.
#include "sim/regular_file.hpp"
#include "support/fifo.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

using namespace saycan::sim;
using saycan::test::Fifo;
using saycan::test::seconds_since;
using saycan::test::TempDir;

namespace {

std::string read_error(const std::filesystem::path& path, std::uint64_t max_bytes) {
  try {
    read_regular_file(path, max_bytes, "a test file");
  } catch (const FileReadError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << "does not name the file: " << e.what();
    return e.reason();
  }
  ADD_FAILURE() << "read " << path;
  return "";
}

TEST(RegularFile, ReadsARegularFileWhole) {
  TempDir dir;
  const std::string text(100000, 'x');
  EXPECT_EQ(read_regular_file(dir.write("a.txt", text), 100000, "a test file"), text);
  EXPECT_EQ(read_regular_file(dir.write("empty.txt", ""), 10, "a test file"), "");
}

TEST(RegularFile, RefusesAFifoWithoutWaitingForAWriter) {
  TempDir dir;
  const Fifo fifo(dir / "pipe");
  const auto start = std::chrono::steady_clock::now();
  const std::string why = read_error(fifo.path(), 1000);
  EXPECT_NE(why.find("a FIFO, not a regular file"), std::string::npos) << why;
  EXPECT_LT(seconds_since(start), 3.0);
}

TEST(RegularFile, RefusesADeviceThatNeverEnds) {
  const std::string why = read_error("/dev/zero", 1000);
  EXPECT_NE(why.find("a character device"), std::string::npos) << why;
}

TEST(RegularFile, RefusesADirectory) {
  TempDir dir;
  EXPECT_NE(read_error(dir.path(), 1000).find("a directory"), std::string::npos);
}

TEST(RegularFile, RefusesAFileOverTheCapNamingTheLimit) {
  TempDir dir;
  const std::string why = read_error(dir.write("big.txt", std::string(2049, 'x')), 2048);
  EXPECT_NE(why.find("more than 2 KiB, the limit for a test file"), std::string::npos) << why;
}

TEST(RegularFile, AFileInProcWithoutASizeIsStillCapped) {
  // /proc/self/maps says it is 0 bytes long; what it holds is read up to the cap.
  EXPECT_NE(read_error("/proc/self/maps", 16).find("more than 16 bytes"), std::string::npos);
}

TEST(RegularFile, ThePrefixOfAFileIsReadWithoutTheRest) {
  TempDir dir;
  const RegularFile file(dir.write("m.bin", "SAYCANUV and more"), "a test file");
  EXPECT_EQ(file.read_prefix(8), "SAYCANUV");
  EXPECT_EQ(file.size(), 17u);
}

}  // namespace
