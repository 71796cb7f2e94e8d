#include "lm/mapped_file.hpp"

#include <gtest/gtest.h>

#include <system_error>

#include "gguf_writer.hpp"
#include "lm/gguf_error.hpp"
#include "lm/gguf_file.hpp"
#include "support/fifo.hpp"
#include "support/temp_dir.hpp"

namespace saycan::lm {
namespace {

TEST(MappedFile, MapsContentsAndMovesWithoutRemapping) {
  test::TempDir dir;
  const auto path = dir.write("bytes.bin", {1, 2, 3, 4, 5});
  MappedFile mapped(path);
  ASSERT_EQ(mapped.size(), 5u);
  EXPECT_EQ(std::to_integer<int>(mapped.bytes()[4]), 5);
  const std::byte* address = mapped.bytes().data();
  MappedFile moved(std::move(mapped));
  EXPECT_EQ(moved.bytes().data(), address);
  EXPECT_TRUE(mapped.bytes().empty());  // NOLINT(bugprone-use-after-move): moved-from is empty
  MappedFile assigned(dir.write("other.bin", {9}));
  assigned = std::move(moved);
  EXPECT_EQ(assigned.bytes().data(), address);
  EXPECT_EQ(assigned.path(), path);
}

TEST(MappedFile, EmptyFileMapsToEmptySpan) {
  test::TempDir dir;
  MappedFile mapped(dir.write("empty.bin", {}));
  EXPECT_EQ(mapped.size(), 0u);
  EXPECT_TRUE(mapped.bytes().empty());
}

TEST(MappedFile, MissingFileNamesPath) {
  try {
    MappedFile mapped("/nonexistent/saycan/x.gguf");
    FAIL();
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/saycan/x.gguf: cannot open"), std::string::npos);
  }
}

TEST(MappedFile, AFifoGivenAsAModelIsRefusedWithoutWaitingForAWriter) {
  const saycan::test::TempDir dir;
  const saycan::test::Fifo fifo(dir / "model.gguf");
  const auto start = std::chrono::steady_clock::now();
  try {
    GgufFile::open(fifo.path());
    FAIL() << "opened a FIFO";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_LT(saycan::test::seconds_since(start), 3.0);
}

}  // namespace
}  // namespace saycan::lm
