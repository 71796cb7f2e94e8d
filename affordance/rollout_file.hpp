// The rollout data file that `saycan collect` writes and the trainer reads: one record per
// attempted skill. Collection runs for hours and may be killed at any moment, so every record
// is written whole with one write(2) as soon as it is made (nothing waits in a user-space
// buffer), and a reader accepts a file cut anywhere: it returns the whole records and reports
// the cut tail instead of failing. Damage anywhere else is an error naming the record.
//
// Format version 2, little-endian, floats IEEE-754 binary32:
//
//   header   magic 8 bytes "SAYCANRO", u32 version 2,
//            u32 length + bytes: the feature layout (the caller's, usually JSON),
//            u32 length + bytes: the robot's name (the URDF's),
//            u32 length + bytes: the digest of its robot files (sim/robot_identity.hpp),
//            u32 state_dim, u32 goal_dim,
//            u64 FNV-1a 64 of the header bytes before it
//   record   u32 marker "RREC", u32 payload length P = 4·(state_dim + goal_dim) + 17,
//            payload: state_dim f32 state features, goal_dim f32 goal features,
//                     u8 success (0 or 1), f32 simulated duration (s), i32 goal id,
//                     i64 state id,
//            u64 FNV-1a 64 of the marker, the length and the payload
//
// Every record has the same size, fixed by the header; the marker and the length make each
// one self-delimiting and checkable on its own. The robot is what a model trained on the file
// records as the robot it drives; version 1, which named none, is refused.
#pragma once

#include "affordance/dataset.hpp"
#include "affordance/file_error.hpp"
#include "sim/robot_identity.hpp"

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::affordance {

inline constexpr std::string_view kRolloutFileMagic{"SAYCANRO", 8};
// A rollout file holds at most this, read whole into memory; the 48,000 rollouts the shipped
// model was trained on take about 30 MB.
inline constexpr std::uint64_t kMaxRolloutFileBytes = std::uint64_t{1} << 30;
inline constexpr std::uint32_t kRolloutFileVersion = 2;

struct RolloutRecord {
  std::vector<float> state;
  std::vector<float> goal;
  bool success = false;
  float duration = 0;  // simulated seconds
  std::int32_t goal_id = 0;
  std::int64_t state_id = 0;
};

class RolloutWriter {
 public:
  enum class Mode {
    create,  // a new file; an existing one is replaced
    resume,  // append to an existing file of the same robot, layout and sizes, after dropping
             // a cut tail (collection continuing after a kill); creates the file if there is none
  };

  // Throws RolloutFileError (cannot create, or for resume: unreadable, another robot, other
  // layout or sizes).
  RolloutWriter(const std::filesystem::path& path, std::string_view layout, const sim::RobotIdentity& robot,
                int state_dim, int goal_dim, Mode mode = Mode::create);
  ~RolloutWriter();
  RolloutWriter(const RolloutWriter&) = delete;
  RolloutWriter& operator=(const RolloutWriter&) = delete;

  // Thread-safe; the record is on its way to disk (in the kernel) when this returns, so a
  // kill of the process loses nothing appended. Throws std::invalid_argument for wrong sizes,
  // non-finite values or success not 0/1, RolloutFileError for a failed write.
  void append(std::span<const float> state, std::span<const float> goal, bool success, float duration,
              std::int32_t goal_id, std::int64_t state_id);
  void append(const RolloutRecord& r) { append(r.state, r.goal, r.success, r.duration, r.goal_id, r.state_id); }

  // Records in the file, those before a resume included.
  std::size_t records() const;
  const std::filesystem::path& path() const { return path_; }
  // Flushes to the device (fsync) and closes; the destructor closes without the sync.
  // Throws RolloutFileError.
  void close();

 private:
  std::filesystem::path path_;
  int state_dim_, goal_dim_;
  int fd_ = -1;
  std::size_t records_ = 0;
  mutable std::mutex mutex_;
};

class RolloutReader {
 public:
  // Reads and checks the whole file. Throws RolloutFileError for an unreadable file, a bad
  // header, or a damaged record (naming its index, from 0); a cut tail is not an error.
  explicit RolloutReader(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  const std::string& layout() const { return layout_; }
  // The robot whose skills made the rollouts.
  const sim::RobotIdentity& robot() const { return robot_; }
  int state_dim() const { return state_dim_; }
  int goal_dim() const { return goal_dim_; }
  std::size_t records() const { return static_cast<std::size_t>(data_.size()); }

  // Bytes after the last whole record (a cut write); 0 for a clean file.
  std::size_t ignored_tail_bytes() const { return ignored_tail_; }
  // "ignored 37 trailing bytes of a partial record", or empty.
  std::string tail_message() const;
  // Where the whole records end: what a resumed writer truncates to.
  std::size_t valid_bytes() const { return valid_bytes_; }

  // Throws RolloutFileError naming what differs, when the file was collected with other features.
  void require_layout(std::string_view expected_layout) const;

  const Dataset& dataset() const { return data_; }
  Dataset take_dataset() { return std::move(data_); }
  RolloutRecord record(std::size_t index) const;

 private:
  std::filesystem::path path_;
  std::string layout_;
  sim::RobotIdentity robot_;
  int state_dim_ = 0, goal_dim_ = 0;
  Dataset data_;
  std::size_t ignored_tail_ = 0, valid_bytes_ = 0;
};

}  // namespace saycan::affordance
