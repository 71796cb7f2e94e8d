// The affordance model file (.uvfa): a trained UvfaModel with everything needed to refuse it
// when it does not fit the running code. Never silently used: a file of another version, of
// another feature layout, damaged, cut short or with non-finite weights throws
// ModelFileError naming the path and the reason.
//
// Format version 1, all integers unsigned 32-bit and floats IEEE-754 binary32, little-endian:
//
//   magic           8 bytes  "SAYCANUV"
//   version         u32      1
//   layout          u32 length + UTF-8 bytes  feature layout (the caller's, usually JSON)
//   metadata        u32 length + UTF-8 bytes  free text, e.g. JSON provenance (seed, data, AUC)
//   state stream    u32 count n ≥ 2, then n u32 layer sizes {state_dim, hidden..., k}
//   goal stream     u32 count m ≥ 2, then m u32 layer sizes {goal_dim, hidden..., k}
//   embedding       u32      k (both streams end in it)
//   bias            f32      b
//   state layers    per layer: weight out × in, row by row (each output's inputs in turn, the
//                   order of PyTorch's Linear.weight), then bias out
//   goal layers     the same
//   checksum        u64      FNV-1a 64 over every byte before it
//
// Loading checks, in order: the magic, the version, every count and size against the bytes
// left before reading what it describes (so a cut or garbled file cannot allocate or read
// past the end), the checksum, that nothing follows it, that every weight is finite, and
// last the layout, so the integrity errors come before the compatibility one.
#pragma once

#include "affordance/file_error.hpp"
#include "affordance/uvfa_model.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace saycan::affordance {

inline constexpr std::string_view kModelFileMagic{"SAYCANUV", 8};
// A model file holds at most this; the shipped one is 72 KB.
inline constexpr std::uint64_t kMaxModelFileBytes = std::uint64_t{64} << 20;
inline constexpr std::uint32_t kModelFileVersion = 1;

struct ModelFile {
  UvfaModel model;
  std::string layout;
  std::string metadata;
};

// Atomic (temporary file + rename): on failure the previous file at `path`, if any, is intact.
void save_model(const std::filesystem::path& path, const UvfaModel& model, std::string_view layout,
                std::string_view metadata = {});

// Loads and checks, including that the file's layout matches `expected_layout`.
ModelFile load_model(const std::filesystem::path& path, std::string_view expected_layout);

// Every check but the layout's, for tools that inspect a file (`layout` says what it is for).
ModelFile read_model_file(const std::filesystem::path& path);

}  // namespace saycan::affordance
