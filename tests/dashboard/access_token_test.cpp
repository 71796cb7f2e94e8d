#include "dashboard/access_token.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace saycan::dashboard {
namespace {

TEST(AccessToken, NewTokensAreLongAndDiffer) {
  const auto a = new_access_token(), b = new_access_token();
  EXPECT_EQ(a.size(), 32u);
  EXPECT_NE(a, b);
}

TEST(AccessToken, OnlyTheExactBearerHeaderAuthorizes) {
  const std::string token = "0123456789abcdef0123";
  EXPECT_TRUE(authorizes("Bearer " + token, token));
  EXPECT_FALSE(authorizes("", token));
  EXPECT_FALSE(authorizes(token, token));
  EXPECT_FALSE(authorizes("Bearer " + token + "x", token));
  EXPECT_FALSE(authorizes("Bearer 0123456789abcdef0124", token));
  EXPECT_FALSE(authorizes("bearer " + token, token));
}

TEST(AccessToken, ReadsAFileAndRefusesBadOnes) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("saycan-token-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  EXPECT_EQ(read_access_token(write("good", "  s3cret-s3cret-s3cret\n")), "s3cret-s3cret-s3cret");
  EXPECT_THROW(read_access_token(write("short", "abc\n")), std::runtime_error);
  EXPECT_THROW(read_access_token(write("space", "s3cret s3cret s3cret\n")), std::runtime_error);
  EXPECT_THROW(read_access_token(write("long", std::string(300, 'a'))), std::runtime_error);
  EXPECT_THROW(read_access_token(dir / "missing"), std::exception);
  EXPECT_THROW(read_access_token(dir), std::exception);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace saycan::dashboard
