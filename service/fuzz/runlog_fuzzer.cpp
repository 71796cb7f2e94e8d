// libFuzzer entry for the run log a restarted service reads: the input is the log file, cut at
// the first "\n--\n" into ROBOT.jsonl.1 (the rotated part) and ROBOT.jsonl. Any bytes must open
// as a log, its unreadable lines skipped and a broken last line moved aside, or be refused with
// std::runtime_error; what it held is then looked at as the service would.
#include "service/run_log.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace {

void write_file(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto dir = std::filesystem::temp_directory_path() / ("saycan_fuzz_log_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto cut = input.find("\n--\n");
  if (cut != std::string_view::npos) write_file(dir / "fuzz.jsonl.1", input.substr(0, cut + 1));
  write_file(dir / "fuzz.jsonl", cut == std::string_view::npos ? input : input.substr(cut + 4));
  try {
    saycan::service::RunLog log(dir, "fuzz", 1 << 16, 64);
    auto past = log.take_past();
    for (const auto& s : past.unfinished) (void)past.requests.find(s.request_id);
    for (const auto& s : past.finished) (void)past.requests.find(s.request_id);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
