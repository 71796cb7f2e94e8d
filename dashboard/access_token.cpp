#include "dashboard/access_token.hpp"

#include "sim/regular_file.hpp"

#include <cstdio>
#include <random>
#include <stdexcept>

namespace saycan::dashboard {
namespace {

constexpr std::size_t kMinTokenChars = 16, kMaxTokenChars = 256;

}  // namespace

std::string new_access_token() {
  std::random_device source;  // getrandom(2) on Linux
  std::string token;
  for (int i = 0; i < 4; ++i) {
    char buffer[9];
    std::snprintf(buffer, sizeof buffer, "%08x", static_cast<unsigned>(source()));
    token += buffer;
  }
  return token;
}

std::string read_access_token(const std::filesystem::path& file) {
  const std::string text = sim::read_regular_file(file, 4096, "a token file");
  const auto first = text.find_first_not_of(" \t\r\n");
  const auto last = text.find_last_not_of(" \t\r\n");
  const std::string token = first == std::string::npos ? "" : text.substr(first, last - first + 1);
  if (token.size() < kMinTokenChars || token.size() > kMaxTokenChars) {
    throw std::runtime_error(file.string() + ": a token must be 16 to 256 characters, not " +
                             std::to_string(token.size()));
  }
  for (const char c : token) {
    if (c <= ' ' || c > '~')
      throw std::runtime_error(file.string() + ": a token holds printable ASCII characters only, without spaces");
  }
  return token;
}

bool authorizes(const std::string& header, const std::string& token) {
  const std::string expected = "Bearer " + token;
  if (header.size() != expected.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < header.size(); ++i) difference |= static_cast<unsigned char>(header[i] ^ expected[i]);
  return difference == 0;
}

}  // namespace saycan::dashboard
