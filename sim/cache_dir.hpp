// Where saycan keeps what it can recompute but would rather not (the self-collision matrices of
// robots): $SAYCAN_CACHE_DIR, else $XDG_CACHE_HOME/saycan, else ~/.cache/saycan. Nothing in it
// is needed; deleting the folder only costs the time to fill it again.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

namespace saycan::sim {

// Empty when no variable names a folder (no HOME either): the caller then works uncached.
std::filesystem::path cache_dir();

// A file of the cache: `dir`/`kind`-DIGEST.bin, the digest in 16 hex digits.
std::filesystem::path cache_file(const std::filesystem::path& dir, std::string_view kind, std::uint64_t digest);

}  // namespace saycan::sim
