// The service's run log: an append-only file of JSON lines, DIR/ROBOT.jsonl, with every
// request as it came, every step (its whole score table) and every status. Each line is
// flushed as it is written, so a killed service loses at most the line it was writing. A
// service started again reads the log first: what it left unfinished is answered (FAILED),
// and past runs are shown again to whoever asks for statuses.
//
//   {"time": "2026-01-02T03:04:05.678Z", "event": "request", "request_id", "instruction", "mode", "step_limit"}
//   {"time", "event": "step", "request_id", "step": {planner::to_json(StepRecord)}}
//   {"time", "event": "status", "request_id", "state", "step", "message"}
#pragma once

#include "planner/run_result.hpp"
#include "service/messages.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace saycan::service {

class RunLog {
 public:
  struct Past {
    std::vector<Status> unfinished;         // last status ACCEPTED or RUNNING
    std::vector<Status> finished;           // in the order they ended
    std::vector<std::string> request_ids;   // every request the log knows
    std::vector<std::string> skipped;       // lines that could not be read, as "FILE:LINE: why"
  };

  // Reads what the log holds, then opens it for appending (making DIR). Throws
  // std::runtime_error naming the file when it cannot be read or written.
  RunLog(const std::filesystem::path& dir, const std::string& robot_id);

  const std::filesystem::path& path() const { return path_; }
  const Past& past() const { return past_; }

  void request(const Instruction& instruction);
  void step(const std::string& request_id, const planner::StepRecord& step);
  void status(const Status& status);

 private:
  void append(const std::string& line);

  std::filesystem::path path_;
  Past past_;
  std::mutex mutex_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
};

}  // namespace saycan::service
