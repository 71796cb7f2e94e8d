#include "sim/cache_dir.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace saycan::sim {
namespace {

std::filesystem::path env_path(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::filesystem::path(value) : std::filesystem::path();
}

}  // namespace

std::filesystem::path cache_dir() {
  if (auto dir = env_path("SAYCAN_CACHE_DIR"); !dir.empty()) return dir;
  // The XDG spec says a relative value is to be ignored.
  if (auto xdg = env_path("XDG_CACHE_HOME"); xdg.is_absolute()) return xdg / "saycan";
  if (auto home = env_path("HOME"); !home.empty()) return home / ".cache" / "saycan";
  return {};
}

std::filesystem::path cache_file(const std::filesystem::path& dir, std::string_view kind, std::uint64_t digest) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(digest));
  return dir / (std::string(kind) + "-" + hex + ".bin");
}

}  // namespace saycan::sim
