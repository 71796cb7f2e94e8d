// The rollout data file: a round trip, the robot that made it included, a file cut anywhere in
// its last record still gives all the whole records before it (the kill case), a damaged record
// is an error naming its index, appends from many threads interleave whole records only, and a
// file of version 1, which named no robot, is refused with what to do.
#include "affordance/rollout_file.hpp"

#include "affordance_test_util.hpp"
#include "sim/binary_io.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>

namespace {

using namespace saycan::affordance;
using affordance_test::error_message;
using affordance_test::read_bytes;
using affordance_test::write_bytes;
using saycan::test::TempDir;

const std::string kLayout = R"({"state": {"dim": 3}, "goal": {"dim": 2}})";
const saycan::sim::RobotIdentity kRobot{"saycan_robot", "de1a722063c4d122"};
constexpr std::size_t kRecordSize = 4 + 4 + 4 * (3 + 2) + 17 + 8;

RolloutRecord make_record(int i) {
  return {{static_cast<float>(i), 0.5f * static_cast<float>(i), -1.0f},
          {static_cast<float>(i % 4), 2.0f},
          i % 3 == 0,
          1.5f + static_cast<float>(i),
          i % 4,
          1000000000000LL + i};
}

std::filesystem::path write_file(const TempDir& dir, int records) {
  const auto path = dir / "rollouts.bin";
  RolloutWriter w(path, kLayout, kRobot, 3, 2);
  for (int i = 0; i < records; ++i) w.append(make_record(i));
  w.close();
  return path;
}

void expect_records(const RolloutReader& r, int count) {
  ASSERT_EQ(r.records(), static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const RolloutRecord got = r.record(static_cast<std::size_t>(i)), want = make_record(i);
    EXPECT_EQ(got.state, want.state) << i;
    EXPECT_EQ(got.goal, want.goal) << i;
    EXPECT_EQ(got.success, want.success) << i;
    EXPECT_EQ(got.duration, want.duration) << i;
    EXPECT_EQ(got.goal_id, want.goal_id) << i;
    EXPECT_EQ(got.state_id, want.state_id) << i;
  }
}

TEST(RolloutFile, RoundTripAsRecordsAndAsMatrices) {
  TempDir dir;
  const auto path = write_file(dir, 5);
  const RolloutReader r(path);
  EXPECT_EQ(r.layout(), kLayout);
  EXPECT_EQ(r.robot(), kRobot);
  EXPECT_EQ(r.state_dim(), 3);
  EXPECT_EQ(r.goal_dim(), 2);
  EXPECT_EQ(r.ignored_tail_bytes(), 0u);
  EXPECT_EQ(r.tail_message(), "");
  expect_records(r, 5);
  const Dataset& d = r.dataset();
  EXPECT_NO_THROW(d.check_consistent());
  EXPECT_EQ(d.states.rows(), 5);
  EXPECT_EQ(d.states(4, 1), 2.0f);
  EXPECT_EQ(d.goals(3, 0), 3.0f);
  EXPECT_EQ(d.labels(3), 1.0f);
  EXPECT_EQ(d.labels(4), 0.0f);
  EXPECT_EQ(d.durations(2), 3.5f);
  EXPECT_EQ(d.state_ids[2], 1000000000002LL);
  EXPECT_EQ(r.valid_bytes(), std::filesystem::file_size(path));
  EXPECT_EQ(r.valid_bytes() - 5 * kRecordSize,
            8 + 4 + 4 + kLayout.size() + 4 + kRobot.name.size() + 4 + kRobot.digest.size() + 4 + 4 + 8);  // the header
  EXPECT_NO_THROW(r.require_layout(R"({"goal": {"dim": 2}, "state": {"dim": 3}})"));
  const std::string m =
      error_message<RolloutFileError>([&] { r.require_layout(R"({"state": {"dim": 4}, "goal": {"dim": 2}})"); });
  EXPECT_NE(m.find("at /state/dim the file has 3, this build expects 4"), std::string::npos) << m;
}

TEST(RolloutFile, AnEmptyFileHasAHeaderAndNoRecords) {
  TempDir dir;
  const RolloutReader r(write_file(dir, 0));
  EXPECT_EQ(r.records(), 0u);
  EXPECT_EQ(r.dataset().states.cols(), 3);
}

TEST(RolloutFile, CutAnywhereInTheLastRecordGivesThePreviousOnes) {
  TempDir dir;
  const auto bytes = read_bytes(write_file(dir, 4));
  const std::size_t last = bytes.size() - kRecordSize;
  const auto cut_path = dir / "cut.bin";
  for (std::size_t cut = last; cut <= bytes.size(); ++cut) {
    write_bytes(cut_path, {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut)});
    const RolloutReader r(cut_path);
    const bool whole = cut == bytes.size();
    expect_records(r, whole ? 4 : 3);
    EXPECT_EQ(r.ignored_tail_bytes(), whole ? 0 : cut - last);
    EXPECT_EQ(r.valid_bytes(), whole ? bytes.size() : last);
    if (!whole && cut > last) {
      EXPECT_EQ(r.tail_message(), "ignored " + std::to_string(cut - last) + " trailing bytes of a partial record");
    }
  }
}

TEST(RolloutFile, DamageInAMiddleRecordIsAnErrorNamingIt) {
  TempDir dir;
  const auto path = write_file(dir, 5);
  const auto bytes = read_bytes(path);
  const std::size_t header = bytes.size() - 5 * kRecordSize;
  const auto bad = dir / "bad.bin";
  // Every byte of record 2, one at a time: whichever field it hits, record 2 is named.
  for (std::size_t b = 0; b < kRecordSize; ++b) {
    auto damaged = bytes;
    damaged[header + 2 * kRecordSize + b] ^= 0x10;
    write_bytes(bad, damaged);
    const std::string m = error_message<RolloutFileError>([&] { RolloutReader{bad}; });
    EXPECT_NE(m.find("record 2 (at byte " + std::to_string(header + 2 * kRecordSize) + ")"), std::string::npos)
        << "byte " << b << ": " << m;
  }
  auto damaged = bytes;
  damaged[header + 2 * kRecordSize + 20] ^= 0x10;  // in the features
  write_bytes(bad, damaged);
  EXPECT_NE(error_message<RolloutFileError>([&] { RolloutReader{bad}; }).find("checksum mismatch"), std::string::npos);
  // Damage in a cut last record is damage, not a cut: the bytes that are there are wrong.
  damaged = {bytes.begin(), bytes.end() - 10};
  damaged[header + 4 * kRecordSize] ^= 0x01;
  write_bytes(bad, damaged);
  EXPECT_NE(error_message<RolloutFileError>([&] { RolloutReader{bad}; }).find("record 4"), std::string::npos);
}

TEST(RolloutFile, BadHeadersAreErrors) {
  TempDir dir;
  const auto bytes = read_bytes(write_file(dir, 1));
  const auto bad = dir / "bad.bin";
  auto refusal = [&](std::vector<std::uint8_t> b) {
    write_bytes(bad, b);
    return error_message<RolloutFileError>([&] { RolloutReader{bad}; });
  };
  auto b = bytes;
  b[0] = 'X';
  EXPECT_NE(refusal(b).find("not a saycan rollout file"), std::string::npos);
  b = bytes;
  b[8] = 3;
  EXPECT_NE(refusal(b).find("written by format version 3; this build reads version 2"), std::string::npos);
  b = bytes;
  b[20] ^= 1;  // in the layout
  EXPECT_NE(refusal(b).find("header checksum mismatch"), std::string::npos);
  b = bytes;
  b[16 + kLayout.size() + 4] ^= 1;  // in the robot's name
  EXPECT_NE(refusal(b).find("header checksum mismatch"), std::string::npos);
  // A length past what a header can hold is damage, found before reading what it would cover.
  b = bytes;
  b[16 + kLayout.size() + 2] = 0x40;  // the robot name's length, now 4 MiB and more
  EXPECT_NE(refusal(b).find("the header's length of the robot's name, "), std::string::npos) << refusal(b);
  b = bytes;
  b[16 + kLayout.size() + 4 + kRobot.name.size() + 3] = 1;  // the digest's, 16 MiB and more
  EXPECT_NE(refusal(b).find("is impossible (the header is damaged)"), std::string::npos) << refusal(b);
  const std::size_t header = bytes.size() - kRecordSize;
  for (std::size_t cut = 0; cut < header; ++cut) {
    const std::string m = refusal({bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(cut)});
    EXPECT_NE(m.find("truncated at byte " + std::to_string(cut)), std::string::npos) << cut << ": " << m;
    EXPECT_NE(m.find(bad.string()), std::string::npos);
  }
  EXPECT_THROW(RolloutReader{dir / "absent.bin"}, RolloutFileError);
}

// Version 1 as `saycan collect` wrote it: the header without the robot.
std::vector<std::uint8_t> version_1_file() {
  saycan::sim::ByteWriter w;
  w.raw(kRolloutFileMagic);
  w.u32(1);
  w.string(kLayout);
  w.u32(3);
  w.u32(2);
  w.checksum();
  return w.bytes();
}

TEST(RolloutFile, AVersion1FileIsRefusedSayingToCollectAgain) {
  TempDir dir;
  const auto path = dir / "old.bin";
  write_bytes(path, version_1_file());
  const std::string m = error_message<RolloutFileError>([&] { RolloutReader{path}; });
  EXPECT_EQ(m, path.string() +
                   ": written by format version 1, which does not record the robot that made the rollouts; collect "
                   "them again with `saycan collect`");
  // Nor is one resumed: its rollouts would pass for this robot's.
  EXPECT_THROW(RolloutWriter(path, kLayout, kRobot, 3, 2, RolloutWriter::Mode::resume), RolloutFileError);
}

TEST(RolloutFile, AppendRefusesWhatItCannotWriteFaithfully) {
  TempDir dir;
  RolloutWriter w(dir / "r.bin", kLayout, kRobot, 3, 2);
  const std::vector<float> s{1, 2, 3}, g{1, 2};
  EXPECT_THROW(w.append(std::vector<float>{1, 2}, g, true, 1, 0, 0), std::invalid_argument);
  EXPECT_THROW(w.append(s, std::vector<float>{1, 2, 3}, true, 1, 0, 0), std::invalid_argument);
  EXPECT_THROW(w.append(std::vector<float>{1, NAN, 3}, g, true, 1, 0, 0), std::invalid_argument);
  EXPECT_THROW(w.append(s, g, true, INFINITY, 0, 0), std::invalid_argument);
  w.append(s, g, true, 1, 0, 0);
  EXPECT_EQ(w.records(), 1u);
  w.close();
  EXPECT_THROW(w.append(s, g, true, 1, 0, 0), RolloutFileError);
  EXPECT_EQ(RolloutReader(dir / "r.bin").records(), 1u);
}

TEST(RolloutFile, RecordsAreReadableWhileTheWriterIsStillOpen) {
  TempDir dir;
  RolloutWriter w(dir / "live.bin", kLayout, kRobot, 3, 2);
  for (int i = 0; i < 3; ++i) w.append(make_record(i));
  expect_records(RolloutReader(dir / "live.bin"), 3);  // no close, no flush call: already in the file
}

TEST(RolloutFile, ConcurrentAppendsWriteWholeRecords) {
  TempDir dir;
  const auto path = dir / "threads.bin";
  constexpr int kThreads = 4, kEach = 200;
  {
    RolloutWriter w(path, kLayout, kRobot, 3, 2);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
      threads.emplace_back([&w, t] {
        for (int i = 0; i < kEach; ++i) {
          // Every field derived from (t, i), so a torn or mixed record would not add up.
          const float x = static_cast<float>(t * 1000 + i);
          w.append(std::vector<float>{x, x + 1, x + 2}, std::vector<float>{x, -x}, i % 2 == 0, x, t, t * 1000 + i);
        }
      });
    for (auto& th : threads) th.join();
    EXPECT_EQ(w.records(), static_cast<std::size_t>(kThreads * kEach));
  }
  const RolloutReader r(path);
  ASSERT_EQ(r.records(), static_cast<std::size_t>(kThreads * kEach));
  std::set<std::int64_t> seen;
  for (std::size_t k = 0; k < r.records(); ++k) {
    const RolloutRecord rec = r.record(k);
    const float x = static_cast<float>(rec.state_id);
    EXPECT_EQ(rec.state, (std::vector<float>{x, x + 1, x + 2}));
    EXPECT_EQ(rec.goal, (std::vector<float>{x, -x}));
    EXPECT_EQ(rec.goal_id, rec.state_id / 1000);
    EXPECT_EQ(rec.success, (rec.state_id % 1000) % 2 == 0);
    seen.insert(rec.state_id);
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kThreads * kEach));
}

TEST(RolloutFile, ResumeDropsTheCutTailAndAppends) {
  TempDir dir;
  const auto path = write_file(dir, 3);
  auto bytes = read_bytes(path);
  bytes.resize(bytes.size() - 7);  // killed in the middle of record 2
  write_bytes(path, bytes);
  {
    RolloutWriter w(path, kLayout, kRobot, 3, 2, RolloutWriter::Mode::resume);
    EXPECT_EQ(w.records(), 2u);
    for (int i = 2; i < 6; ++i) w.append(make_record(i));
  }
  const RolloutReader r(path);
  expect_records(r, 6);
  EXPECT_EQ(r.ignored_tail_bytes(), 0u);
  // Resuming needs the same features.
  const std::string m = error_message<RolloutFileError>([&] {
    RolloutWriter(path, R"({"state": {"dim": 3}, "goal": {"dim": 9}})", kRobot, 3, 2, RolloutWriter::Mode::resume);
  });
  EXPECT_NE(m.find("cannot resume"), std::string::npos) << m;
  EXPECT_THROW(RolloutWriter(path, kLayout, kRobot, 3, 4, RolloutWriter::Mode::resume), RolloutFileError);
  // And the same robot, named with both robots when it is another.
  const saycan::sim::RobotIdentity panda{"panda", "0123456789abcdef"};
  const std::string other =
      error_message<RolloutFileError>([&] { RolloutWriter(path, kLayout, panda, 3, 2, RolloutWriter::Mode::resume); });
  EXPECT_EQ(other, path.string() +
                       ": cannot resume: the file holds rollouts of robot saycan_robot (digest de1a722063c4d122), not "
                       "of panda (digest 0123456789abcdef); collect into another file");
  expect_records(RolloutReader(path), 6);  // untouched
  // Resuming a file that does not exist starts it.
  RolloutWriter fresh(dir / "new.bin", kLayout, kRobot, 3, 2, RolloutWriter::Mode::resume);
  fresh.append(make_record(0));
  fresh.close();
  expect_records(RolloutReader(dir / "new.bin"), 1);
}

}  // namespace
