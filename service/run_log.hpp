// The service's run log: an append-only file of JSON lines, DIR/ROBOT.jsonl, with every
// request as it came, every step (its whole score table) and every status. Each line is
// flushed as it is written, so a killed service loses at most the line it was writing. A
// service started again reads the log first: what it left unfinished is answered (FAILED),
// the last final statuses are shown again to whoever asks for statuses, and the most recent
// request ids are remembered, so that a resent one does not run again. What it keeps of the
// log is bounded (kRetainedStatuses statuses, kRememberedRequests ids by their hash), not the
// log's length: a service restarted on a log of a million requests holds no more than on one
// of a hundred thousand.
//
//   {"time": "2026-01-02T03:04:05.678Z", "event": "request", "request_id", "instruction", "mode", "step_limit"}
//   {"time", "event": "step", "request_id", "step": {planner::to_json(StepRecord)}}
//   {"time", "event": "status", "request_id", "state", "step", "message"}
//   {"time", "event": "omitted", "line_bytes", "line_fnv1a64"}
//
// What a client sends is not written whole when it is too long to be used: a request id, an
// instruction or a mode over its limit is written as its size and digest ("instruction_bytes",
// "instruction_fnv1a64": FNV-1a 64, 16 hex digits), and a line over kMaxLogLineBytes as an
// "omitted" line. So one client cannot fill the disk with one sample.
//
// The directory is locked (LogDirectoryLock) while the log is open. A last line cut short by
// a kill is moved aside on restart, to ROBOT.jsonl.broken, so the file is whole JSON lines
// again. Past max_bytes the file is rotated: ROBOT.jsonl becomes ROBOT.jsonl.1 (.1 becomes
// .2, ..., up to kRotatedLogsKept), and the new file starts with the request and last status
// of every request still waiting or running, so that a restart reading ROBOT.jsonl.1 and
// ROBOT.jsonl knows them all.
#pragma once

#include "planner/run_result.hpp"
#include "service/log_directory_lock.hpp"
#include "service/messages.hpp"
#include "service/remembered_requests.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace saycan::service {

inline constexpr std::uintmax_t kDefaultLogMaxBytes = 64ull << 20;
inline constexpr int kRotatedLogsKept = 4;
inline constexpr std::size_t kMaxLogLineBytes = 1 << 20;
// Final statuses handed to late joiners on the status topic, a restarted service's included.
inline constexpr std::size_t kRetainedStatuses = 100;

class RunLog {
 public:
  struct Past {
    std::vector<Status> unfinished;  // last status ACCEPTED or RUNNING, in the order they came
    std::vector<Status> finished;    // the last kRetainedStatuses to end, in the order they ended
    // The most recent requests the log knows, with the state each last reached; the unfinished
    // ones among them whatever their age.
    RememberedRequests requests;
    std::vector<std::string> skipped;  // lines that could not be read, as "FILE:LINE: why"
    std::string moved_aside;           // what was done with a broken last line, or ""
  };

  // Locks DIR (making it), reads what the log holds (ROBOT.jsonl.1, then ROBOT.jsonl),
  // remembering the last `remembered` request ids, then opens it for appending. Throws
  // std::runtime_error naming the file, or the directory's holder, when it cannot be locked,
  // read or written.
  RunLog(const std::filesystem::path& dir, const std::string& robot_id, std::uintmax_t max_bytes = kDefaultLogMaxBytes,
         std::size_t remembered = kRememberedRequests);

  const std::filesystem::path& path() const { return path_; }
  // What the log held when it was opened, handed over once: its new holder keeps the only copy.
  Past take_past() { return std::move(past_); }

  void request(const Instruction& instruction);
  void step(const std::string& request_id, const planner::StepRecord& step);
  void status(const Status& status);

 private:
  // A request still waiting or running: what a rotated log starts with.
  struct Open {
    std::string request_line, status_line;
  };

  void append(const std::string& line);  // with mutex_ held
  void rotate();                         // with mutex_ held
  void open_file();

  LogDirectoryLock lock_;
  std::filesystem::path path_;
  std::uintmax_t max_bytes_;
  Past past_;
  std::mutex mutex_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::uintmax_t bytes_ = 0;          // in the current file
  std::uintmax_t carried_bytes_ = 0;  // of those, what it started with
  std::map<std::string, Open> open_;
};

}  // namespace saycan::service
