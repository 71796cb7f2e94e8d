// The run log on its own: what it caps, what it moves aside, how it rotates, and its lock.
#include "service/run_log.hpp"

#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace saycan::service {
namespace {

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

Instruction instruction(const std::string& id, const std::string& text = "bring me a snack") {
  return {id, "r", text, "", 0};
}

TEST(RunLog, AnOversizedInstructionIsLoggedByItsSizeAndDigest) {
  saycan::test::TempDir dir;
  {
    RunLog log(dir.path(), "r");
    log.request(instruction("big", std::string(10 << 20, 'x')));
    log.request({std::string(100000, 'i'), "r", "go", "", 0});
    log.request({"mode", "r", "go", std::string(5000, 'm'), 0});
    log.status({"big", "r", RequestState::rejected, 0,
                "the instruction is 10485760 bytes long; at most 1000 are accepted", ""});
  }
  const auto lines = lines_of(dir / "r.jsonl");
  ASSERT_EQ(lines.size(), 4u);
  for (const auto& line : lines) EXPECT_LT(line.size(), 1000u);
  const auto big = nlohmann::json::parse(lines[0]);
  EXPECT_FALSE(big.contains("instruction"));
  EXPECT_EQ(big.at("instruction_bytes"), 10 << 20);
  EXPECT_EQ(big.at("instruction_fnv1a64").get<std::string>().size(), 16u);
  EXPECT_EQ(nlohmann::json::parse(lines[1]).at("request_id_bytes"), 100000);
  EXPECT_EQ(nlohmann::json::parse(lines[2]).at("mode_bytes"), 5000);

  // Read again, the log knows the rejected request and nothing of the unusable id.
  RunLog again(dir.path(), "r");
  EXPECT_TRUE(again.past().skipped.empty());
  ASSERT_EQ(again.past().finished.size(), 1u);
  EXPECT_EQ(again.past().finished[0].request_id, "big");
  EXPECT_EQ(again.past().request_ids, (std::vector<std::string>{"big", "mode"}));
}

TEST(RunLog, ABrokenLastLineIsMovedAsideAndTheFileLeftWhole) {
  saycan::test::TempDir dir;
  {
    RunLog log(dir.path(), "r");
    log.request(instruction("a"));
    log.status({"a", "r", RequestState::succeeded, 3, "done after 3 steps", ""});
    log.request(instruction("b"));
  }
  const std::string whole = saycan::test::file_text(dir / "r.jsonl");
  {
    std::ofstream(dir / "r.jsonl", std::ios::binary | std::ios::app)
        << R"({"time": "2026-01-02T03:04:05.678Z", "event": "sta)";
  }

  {
    RunLog log(dir.path(), "r");
    EXPECT_NE(log.past().moved_aside.find("moved the broken last line of " + (dir / "r.jsonl").string()),
              std::string::npos)
        << log.past().moved_aside;
    EXPECT_TRUE(log.past().skipped.empty());
    ASSERT_EQ(log.past().unfinished.size(), 1u);
    EXPECT_EQ(log.past().unfinished[0].request_id, "b");
    EXPECT_EQ(saycan::test::file_text(dir / "r.jsonl"), whole);
    EXPECT_EQ(saycan::test::file_text(dir / "r.jsonl.broken"),
              "{\"time\": \"2026-01-02T03:04:05.678Z\", \"event\": \"sta\n");
    log.status({"b", "r", RequestState::failed, 0, "service restarted before it ran", ""});
  }
  for (const auto& line : lines_of(dir / "r.jsonl")) EXPECT_TRUE(nlohmann::json::accept(line)) << line;
  RunLog again(dir.path(), "r");
  EXPECT_TRUE(again.past().moved_aside.empty());
  EXPECT_TRUE(again.past().unfinished.empty());
  EXPECT_EQ(again.past().finished.size(), 2u);
}

TEST(RunLog, ItRotatesAndCarriesTheOpenRequestsOver) {
  saycan::test::TempDir dir;
  {
    RunLog log(dir.path(), "r", 4096);
    log.request(instruction("open"));
    log.status({"open", "r", RequestState::running, 0, "", ""});
    for (int i = 0; i < 200; ++i) {
      const auto id = "done-" + std::to_string(i);
      log.request(instruction(id));
      log.status({id, "r", RequestState::succeeded, 1, "done after 1 step", ""});
    }
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "r.jsonl.1"));
  EXPECT_TRUE(std::filesystem::exists(dir / "r.jsonl.4"));
  EXPECT_FALSE(std::filesystem::exists(dir / "r.jsonl.5"));
  EXPECT_LE(std::filesystem::file_size(dir / "r.jsonl.1"), 4096u + 1000u);
  // The current file starts with the request still running, so a restart still answers it.
  std::vector<nlohmann::json> open;
  for (const auto& line : lines_of(dir / "r.jsonl")) {
    if (const auto j = nlohmann::json::parse(line); j.at("request_id") == "open") open.push_back(j);
  }
  ASSERT_EQ(open.size(), 2u);
  EXPECT_EQ(open[0].at("event"), "request");
  EXPECT_EQ(open[1].at("state"), "RUNNING");
  RunLog again(dir.path(), "r", 4096);
  ASSERT_EQ(again.past().unfinished.size(), 1u);
  EXPECT_EQ(again.past().unfinished[0].request_id, "open");
  EXPECT_EQ(again.past().unfinished[0].state, RequestState::running);
  EXPECT_EQ(again.past().finished.back().request_id, "done-199");
}

TEST(RunLog, OneLogDirectoryHasOneWriter) {
  saycan::test::TempDir dir;
  RunLog first(dir.path(), "a");
  try {
    RunLog second(dir.path(), "b");
    FAIL() << "a second log opened on a locked directory";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the log directory " + dir.path().string() + " is in use by saycan serve of robot a on host "),
              std::string::npos)
        << what;
    EXPECT_NE(what.find(", pid " + std::to_string(::getpid())), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace saycan::service
