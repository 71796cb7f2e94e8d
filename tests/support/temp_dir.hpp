// A fresh directory under the system's temporary one for the running test, removed with the
// object, so that tests can lay out files of their own.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace saycan::test {

class TempDir {
 public:
  TempDir() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id too: another build's tests may run the same test at the same time. The
    // test's name and a count keep paths apart within a process, where the mesh cache is keyed
    // by path and one test may hold several (saycan::test::run makes one of its own).
    static std::atomic<int> made{0};
    path_ = std::filesystem::temp_directory_path() /
            ("saycan_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" + std::to_string(::getpid()) +
             "_" + std::to_string(made++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::filesystem::path& relative) const { return path_ / relative; }

  // Writes `content` to `relative` in the directory, making its folders, and returns its path.
  std::filesystem::path write(const std::filesystem::path& relative, const std::string& content) const {
    const auto file = path_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace saycan::test
