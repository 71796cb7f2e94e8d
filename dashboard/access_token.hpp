// The token that every write to the dashboard carries (`Authorization: Bearer TOKEN`).
#pragma once

#include <filesystem>
#include <string>

namespace saycan::dashboard {

// 128 random bits as 32 hex digits, from the system's random source.
std::string new_access_token();

// The token a file holds (`--token-file`): one line of 16 to 256 printable ASCII characters
// without spaces, surrounding white space ignored. Throws std::runtime_error naming the file
// and what is wrong.
std::string read_access_token(const std::filesystem::path& file);

// Whether an Authorization header's value is "Bearer TOKEN" with this token; compared in
// time that does not depend on where they differ.
bool authorizes(const std::string& header, const std::string& token);

}  // namespace saycan::dashboard
