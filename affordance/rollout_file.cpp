#include "affordance/rollout_file.hpp"

#include "affordance/layout_compare.hpp"
#include "base/byte_reader.hpp"
#include "sim/binary_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <stdexcept>

namespace saycan::affordance {

using base::ByteReader;
using base::TruncatedRead;
using sim::ByteWriter;
using sim::errno_text;
using sim::fnv1a64;
using sim::read_file_after_magic;
using sim::write_all;

namespace {

constexpr std::string_view kRecordMarker{"RREC", 4};
constexpr std::size_t kRecordFraming = 4 + 4 + 8;     // marker, length, checksum
constexpr std::size_t kFixedPayload = 1 + 4 + 4 + 8;  // success, duration, goal id, state id
// A real layout is a few kilobytes, a robot's name some letters and its digest 16 hex digits;
// a larger length means the header is not one.
constexpr std::uint32_t kMaxLayoutBytes = 16u << 20;
constexpr std::uint32_t kMaxRobotTextBytes = 4096;
constexpr std::uint32_t kMaxDim = 1u << 20;

std::size_t payload_size(int state_dim, int goal_dim) {
  return 4 * (static_cast<std::size_t>(state_dim) + static_cast<std::size_t>(goal_dim)) + kFixedPayload;
}

std::vector<std::uint8_t> encode_header(std::string_view layout, const sim::RobotIdentity& robot, int state_dim,
                                        int goal_dim) {
  ByteWriter w;
  w.raw(kRolloutFileMagic);
  w.u32(kRolloutFileVersion);
  w.string(layout);
  w.string(robot.name);
  w.string(robot.digest);
  w.u32(static_cast<std::uint32_t>(state_dim));
  w.u32(static_cast<std::uint32_t>(goal_dim));
  w.checksum();
  return std::move(w.bytes());
}

// The first 8 bytes every record of the file starts with: a cut record must agree with them
// as far as it goes.
std::array<std::uint8_t, 8> record_prefix(std::size_t payload) {
  ByteWriter w;
  w.raw(kRecordMarker);
  w.u32(static_cast<std::uint32_t>(payload));
  std::array<std::uint8_t, 8> out{};
  std::copy(w.bytes().begin(), w.bytes().end(), out.begin());
  return out;
}

void check_finite(std::span<const float> values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw std::invalid_argument(std::string("rollout record: ") + what + " " + std::to_string(i) + " is not finite");
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Writer

RolloutWriter::RolloutWriter(const std::filesystem::path& path, std::string_view layout,
                             const sim::RobotIdentity& robot, int state_dim, int goal_dim, Mode mode)
    : path_(path), state_dim_(state_dim), goal_dim_(goal_dim) {
  if (state_dim < 0 || goal_dim < 0 || static_cast<std::uint32_t>(state_dim) > kMaxDim ||
      static_cast<std::uint32_t>(goal_dim) > kMaxDim)
    throw std::invalid_argument("rollout file: feature sizes " + std::to_string(state_dim) + " and " +
                                std::to_string(goal_dim));
  if (layout.size() > kMaxLayoutBytes) throw std::invalid_argument("rollout file: the layout is too long");
  if (robot.name.size() > kMaxRobotTextBytes || robot.digest.size() > kMaxRobotTextBytes)
    throw std::invalid_argument("rollout file: the robot's name or digest is too long");
  std::error_code ec;
  if (mode == Mode::resume && std::filesystem::exists(path, ec)) {
    const RolloutReader existing(path);
    // One file trains one robot's model: another's rollouts would teach it what its skills cannot do.
    if (existing.robot() != robot)
      throw RolloutFileError(path, "cannot resume: the file holds rollouts of robot " + existing.robot().describe() +
                                       ", not of " + robot.describe() + "; collect into another file");
    const std::string difference = describe_layout_difference(existing.layout(), layout);
    if (!difference.empty())
      throw RolloutFileError(path, "cannot resume: the file has another feature layout: " + difference);
    if (existing.state_dim() != state_dim || existing.goal_dim() != goal_dim)
      throw RolloutFileError(path, "cannot resume: the file has " + std::to_string(existing.state_dim()) +
                                       " state and " + std::to_string(existing.goal_dim()) + " goal features, not " +
                                       std::to_string(state_dim) + " and " + std::to_string(goal_dim));
    // O_APPEND: every write lands at the end, whatever else moves the offset.
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) throw RolloutFileError(path, "cannot open for appending: " + errno_text(errno));
    if (::ftruncate(fd_, static_cast<off_t>(existing.valid_bytes())) != 0) {
      const int e = errno;
      ::close(fd_);
      throw RolloutFileError(path, "cannot drop the partial record at the end: " + errno_text(e));
    }
    records_ = existing.records();
    return;
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw RolloutFileError(path, "cannot create: " + errno_text(errno));
  const auto header = encode_header(layout, robot, state_dim, goal_dim);
  try {
    write_all(fd_, header.data(), header.size());
  } catch (const std::runtime_error& e) {
    ::close(fd_);
    throw RolloutFileError(path, e.what());
  }
}

RolloutWriter::~RolloutWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void RolloutWriter::append(std::span<const float> state, std::span<const float> goal, bool success, float duration,
                           std::int32_t goal_id, std::int64_t state_id) {
  if (state.size() != static_cast<std::size_t>(state_dim_) || goal.size() != static_cast<std::size_t>(goal_dim_))
    throw std::invalid_argument("rollout record: " + std::to_string(state.size()) + " state and " +
                                std::to_string(goal.size()) + " goal features, the file has " +
                                std::to_string(state_dim_) + " and " + std::to_string(goal_dim_));
  // A NaN feature would poison every model trained on the file; refuse it where it is made.
  check_finite(state, "state feature");
  check_finite(goal, "goal feature");
  if (!std::isfinite(duration)) throw std::invalid_argument("rollout record: the duration is not finite");
  ByteWriter w;
  const std::size_t payload = payload_size(state_dim_, goal_dim_);
  w.bytes().reserve(kRecordFraming + payload);
  w.raw(kRecordMarker);
  w.u32(static_cast<std::uint32_t>(payload));
  for (float v : state) w.f32(v);
  for (float v : goal) w.f32(v);
  w.u8(success ? 1 : 0);
  w.f32(duration);
  w.i32(goal_id);
  w.i64(state_id);
  w.checksum();
  std::lock_guard lock(mutex_);
  if (fd_ < 0) throw RolloutFileError(path_, "append after close");
  try {
    write_all(fd_, w.bytes().data(), w.size());
  } catch (const std::runtime_error& e) {
    throw RolloutFileError(path_, std::string(e.what()) + " (record " + std::to_string(records_) + ")");
  }
  ++records_;
}

std::size_t RolloutWriter::records() const {
  std::lock_guard lock(mutex_);
  return records_;
}

void RolloutWriter::close() {
  std::lock_guard lock(mutex_);
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  const bool synced = ::fsync(fd) == 0;
  const int sync_error = errno;
  if (::close(fd) != 0) throw RolloutFileError(path_, "cannot close: " + errno_text(errno));
  if (!synced) throw RolloutFileError(path_, "cannot sync: " + errno_text(sync_error));
}

// ---------------------------------------------------------------------------------------
// Reader

RolloutReader::RolloutReader(const std::filesystem::path& path) : path_(path) {
  auto fail = [&](const std::string& reason) { return RolloutFileError(path, reason); };
  std::vector<std::uint8_t> bytes;
  try {
    bytes = read_file_after_magic(path, kRolloutFileMagic, kMaxRolloutFileBytes, "a rollout file");
  } catch (const std::runtime_error& e) {
    throw fail(e.what());
  }

  // --- Header
  ByteReader r(bytes);
  try {
    const std::size_t have = std::min(bytes.size(), kRolloutFileMagic.size());
    if (std::string_view(reinterpret_cast<const char*>(bytes.data()), have) != kRolloutFileMagic.substr(0, have))
      throw fail("not a saycan rollout file (no \"SAYCANRO\" at the start)");
    r.raw(kRolloutFileMagic.size(), "the magic bytes");
    const std::uint32_t version = r.u32("the format version");
    if (version == 1)
      throw fail(
          "written by format version 1, which does not record the robot that made the rollouts; "
          "collect them again with `saycan collect`");
    if (version != kRolloutFileVersion)
      throw fail("written by format version " + std::to_string(version) + "; this build reads version " +
                 std::to_string(kRolloutFileVersion));
    auto text = [&](std::uint32_t max, const std::string& what) {
      const std::uint32_t size = r.u32("the length of " + what);
      if (size > max)
        throw fail("the header's length of " + what + ", " + std::to_string(size) +
                   ", is impossible (the header is damaged)");
      return r.raw(size, what);
    };
    layout_ = text(kMaxLayoutBytes, "the feature layout");
    robot_.name = text(kMaxRobotTextBytes, "the robot's name");
    robot_.digest = text(kMaxRobotTextBytes, "the robot's digest");
    const std::uint32_t sd = r.u32("the state size"), gd = r.u32("the goal size");
    const std::uint64_t computed = fnv1a64(r.consumed());
    if (r.u64("the header checksum") != computed) throw fail("header checksum mismatch (the header is damaged)");
    if (sd > kMaxDim || gd > kMaxDim)
      throw fail("the header's feature sizes " + std::to_string(sd) + " and " + std::to_string(gd) + " are impossible");
    state_dim_ = static_cast<int>(sd);
    goal_dim_ = static_cast<int>(gd);
  } catch (const TruncatedRead& t) {
    throw fail("truncated at byte " + std::to_string(t.end) + " while reading " + t.what + " of the header");
  }

  // --- Records
  const std::size_t payload = payload_size(state_dim_, goal_dim_);
  const std::size_t record_size = kRecordFraming + payload;
  const auto prefix = record_prefix(payload);
  std::size_t pos = r.offset();
  const std::size_t capacity = (bytes.size() - pos) / record_size;
  const auto n_max = static_cast<Eigen::Index>(capacity);
  data_.states.resize(n_max, state_dim_);
  data_.goals.resize(n_max, goal_dim_);
  data_.labels.resize(n_max);
  data_.durations.resize(n_max);
  data_.goal_ids.reserve(capacity);
  data_.state_ids.reserve(capacity);
  std::vector<float> row(static_cast<std::size_t>(std::max(state_dim_, goal_dim_)));
  for (std::size_t index = 0; pos < bytes.size(); ++index) {
    const std::string at = "record " + std::to_string(index) + " (at byte " + std::to_string(pos) + ")";
    const std::size_t left = bytes.size() - pos;
    // A kill cuts a record short; it does not change the bytes that did reach the file.
    const std::size_t framing = std::min<std::size_t>(left, prefix.size());
    for (std::size_t b = 0; b < framing; ++b)
      if (bytes[pos + b] != prefix[b])
        throw fail(at + (b < 4 ? " does not start with a record marker" : " has a wrong length") +
                   " (the file is damaged)");
    if (left < record_size) {
      ignored_tail_ = left;
      break;
    }
    const std::span<const std::uint8_t> record(bytes.data() + pos, record_size);
    ByteReader rr(record);
    rr.raw(prefix.size(), "the framing");
    const auto i = static_cast<Eigen::Index>(index);
    rr.f32s(row.data(), static_cast<std::size_t>(state_dim_), "the state features");
    for (int c = 0; c < state_dim_; ++c) data_.states(i, c) = row[static_cast<std::size_t>(c)];
    rr.f32s(row.data(), static_cast<std::size_t>(goal_dim_), "the goal features");
    for (int c = 0; c < goal_dim_; ++c) data_.goals(i, c) = row[static_cast<std::size_t>(c)];
    const std::uint8_t success = rr.u8("success");
    const float duration = rr.f32("duration");
    const std::int32_t goal_id = rr.i32("goal id");
    const std::int64_t state_id = rr.i64("state id");
    const std::uint64_t computed = fnv1a64(rr.consumed());
    if (rr.u64("the checksum") != computed) throw fail(at + ": checksum mismatch (the record is damaged)");
    if (success > 1) throw fail(at + ": success is " + std::to_string(success) + ", not 0 or 1");
    if (!data_.states.row(i).allFinite() || !data_.goals.row(i).allFinite() || !std::isfinite(duration))
      throw fail(at + ": a feature or the duration is not finite");
    data_.labels(i) = static_cast<float>(success);
    data_.durations(i) = duration;
    data_.goal_ids.push_back(goal_id);
    data_.state_ids.push_back(state_id);
    pos += record_size;
  }
  valid_bytes_ = pos;
  const auto n = static_cast<Eigen::Index>(data_.goal_ids.size());
  // Only a cut tail can leave rows unfilled, and only one record's worth.
  data_.states.conservativeResize(n, Eigen::NoChange);
  data_.goals.conservativeResize(n, Eigen::NoChange);
  data_.labels.conservativeResize(n);
  data_.durations.conservativeResize(n);
}

std::string RolloutReader::tail_message() const {
  if (ignored_tail_ == 0) return {};
  return "ignored " + std::to_string(ignored_tail_) + " trailing bytes of a partial record";
}

void RolloutReader::require_layout(std::string_view expected_layout) const {
  const std::string difference = describe_layout_difference(layout_, expected_layout);
  if (!difference.empty())
    throw RolloutFileError(path_, "feature layout mismatch (collected with other features): " + difference);
}

RolloutRecord RolloutReader::record(std::size_t index) const {
  if (index >= records())
    throw std::out_of_range("rollout record " + std::to_string(index) + " of " + std::to_string(records()));
  const auto i = static_cast<Eigen::Index>(index);
  RolloutRecord r;
  r.state.assign(data_.states.row(i).begin(), data_.states.row(i).end());
  r.goal.assign(data_.goals.row(i).begin(), data_.goals.row(i).end());
  r.success = data_.labels(i) > 0.5f;
  r.duration = data_.durations(i);
  r.goal_id = data_.goal_ids[index];
  r.state_id = data_.state_ids[index];
  return r;
}

}  // namespace saycan::affordance
