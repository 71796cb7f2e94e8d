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
  const auto past = again.take_past();
  EXPECT_TRUE(past.skipped.empty());
  ASSERT_EQ(past.finished.size(), 1u);
  EXPECT_EQ(past.finished[0].request_id, "big");
  EXPECT_EQ(past.requests.size(), 2u);
  ASSERT_TRUE(past.requests.find("big"));
  EXPECT_EQ(past.requests.find("big")->state, RequestState::rejected);
  ASSERT_TRUE(past.requests.find("mode"));
  EXPECT_EQ(past.requests.find("mode")->state, RequestState::accepted);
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
    const auto past = log.take_past();
    EXPECT_NE(past.moved_aside.find("moved the broken last line of " + (dir / "r.jsonl").string()), std::string::npos)
        << past.moved_aside;
    EXPECT_TRUE(past.skipped.empty());
    ASSERT_EQ(past.unfinished.size(), 1u);
    EXPECT_EQ(past.unfinished[0].request_id, "b");
    EXPECT_EQ(saycan::test::file_text(dir / "r.jsonl"), whole);
    EXPECT_EQ(saycan::test::file_text(dir / "r.jsonl.broken"),
              "{\"time\": \"2026-01-02T03:04:05.678Z\", \"event\": \"sta\n");
    log.status({"b", "r", RequestState::failed, 0, "service restarted before it ran", ""});
  }
  for (const auto& line : lines_of(dir / "r.jsonl")) EXPECT_TRUE(nlohmann::json::accept(line)) << line;
  RunLog again(dir.path(), "r");
  const auto past = again.take_past();
  EXPECT_TRUE(past.moved_aside.empty());
  EXPECT_TRUE(past.unfinished.empty());
  EXPECT_EQ(past.finished.size(), 2u);
}

TEST(RunLog, AStepThatIsNoCountOfStepsSkipsItsLine) {
  saycan::test::TempDir dir;
  {
    RunLog log(dir.path(), "r");
    log.request(instruction("a"));
  }
  {
    std::ofstream out(dir / "r.jsonl", std::ios::binary | std::ios::app);
    for (const char* step : {"1.35e39", "-1", "2.5", "101", "\"3\""})
      out << R"({"event": "status", "request_id": "a", "state": "RUNNING", "step": )" << step << "}\n";
    out << R"({"event": "step", "request_id": "a", "step": {"index": 1e300}})"
        << "\n"
        << R"({"event": "status", "request_id": "a", "state": "RUNNING", "step": 2})"
        << "\n";
  }
  RunLog log(dir.path(), "r");
  const auto past = log.take_past();
  ASSERT_EQ(past.skipped.size(), 6u);
  for (const auto& why : past.skipped) EXPECT_NE(why.find("r.jsonl:"), std::string::npos) << why;
  ASSERT_EQ(past.unfinished.size(), 1u);
  EXPECT_EQ(past.unfinished[0].request_id, "a");
  EXPECT_EQ(past.unfinished[0].step, 2);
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
  const auto past = again.take_past();
  ASSERT_EQ(past.unfinished.size(), 1u);
  EXPECT_EQ(past.unfinished[0].request_id, "open");
  EXPECT_EQ(past.unfinished[0].state, RequestState::running);
  EXPECT_EQ(past.finished.back().request_id, "done-199");
}

// What a restarted service holds of its log is bounded by the caps, not by the log's length:
// the cause of the soak's memory growth was a service keeping every request its log knew.
TEST(RunLog, ALogOfManyMoreRequestsThanRememberedHoldsOnlyTheCaps) {
  saycan::test::TempDir dir;
  constexpr std::size_t kRemembered = 500, kRequests = 5000;
  {
    RunLog log(dir.path(), "r", kDefaultLogMaxBytes, kRemembered);
    log.request(instruction("open-first"));
    log.status({"open-first", "r", RequestState::running, 1, "", ""});
    for (std::size_t i = 0; i < kRequests; ++i) {
      const auto id = "done-" + std::to_string(i);
      log.request(instruction(id));
      log.status({id, "r", RequestState::succeeded, 1, "done after 1 step", ""});
    }
  }
  RunLog again(dir.path(), "r", kDefaultLogMaxBytes, kRemembered);
  const auto past = again.take_past();
  EXPECT_EQ(past.requests.size(), kRemembered);
  EXPECT_EQ(past.requests.forgotten(), kRequests + 1 - kRemembered + 1);  // the open one is remembered again
  EXPECT_EQ(past.finished.size(), kRetainedStatuses);
  EXPECT_EQ(past.finished.front().request_id, "done-" + std::to_string(kRequests - kRetainedStatuses));
  EXPECT_EQ(past.finished.back().request_id, "done-" + std::to_string(kRequests - 1));
  ASSERT_TRUE(past.requests.find("done-" + std::to_string(kRequests - 1)));
  EXPECT_EQ(past.requests.find("done-" + std::to_string(kRequests - 1))->state, RequestState::succeeded);
  EXPECT_FALSE(past.requests.find("done-0"));
  // The oldest request is still open: it is answered FAILED on restart, so it stays known.
  ASSERT_EQ(past.unfinished.size(), 1u);
  EXPECT_EQ(past.unfinished[0].request_id, "open-first");
  ASSERT_TRUE(past.requests.find("open-first"));
  EXPECT_EQ(past.requests.find("open-first")->state, RequestState::running);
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
