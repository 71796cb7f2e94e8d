#include "service/run_log.hpp"

#include "planner/instruction.hpp"
#include "planner/run_json.hpp"
#include "planner/step_limit.hpp"
#include "service/host_name.hpp"
#include "service/message_json.hpp"
#include "sim/binary_io.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <optional>
#include <stdexcept>

namespace saycan::service {
namespace {

// A mode is one of three short names; anything longer is logged by size.
constexpr std::size_t kMaxLoggedModeBytes = 64;
// The service's own messages are short; this bounds one that quotes a long reason.
constexpr std::size_t kMaxLoggedMessageBytes = 16 << 10;

std::string now_utc() {
  const auto now = std::chrono::system_clock::now();
  const auto t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

std::string digest(std::string_view text) {
  const auto h = sim::fnv1a64({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// j[key] = text when it is at most `limit` bytes, else its size and digest.
void put(nlohmann::json& j, const std::string& key, const std::string& text, std::size_t limit) {
  if (text.size() <= limit) {
    j[key] = text;
  } else {
    j[key + "_bytes"] = text.size();
    j[key + "_fnv1a64"] = digest(text);
  }
}

std::string status_line(const Status& status) {
  nlohmann::json j{{"time", now_utc()}, {"event", "status"}};
  put(j, "request_id", status.request_id, kMaxRequestIdBytes);
  j["state"] = state_name(status.state);
  j["step"] = status.step;
  put(j, "message", status.message, kMaxLoggedMessageBytes);
  return dumped(j, -1);
}

// What the lines of a log say of each request, file after file. It holds no more than a
// service keeps, whatever the log's length: the open requests, the last final statuses and
// the remembered ids.
class PastReader {
 public:
  struct Broken {
    std::uintmax_t at = 0;  // where the broken last line starts
    std::string why;
  };

  explicit PastReader(std::size_t remembered) { past_.requests = RememberedRequests(remembered); }

  // Reads `path` (no file: nothing). Returns whether its last line ended in a newline, and
  // sets `broken` when its last line could not be read.
  bool read(const std::filesystem::path& path, std::optional<Broken>& broken) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return true;
    bool ends_in_newline = true;
    std::uintmax_t offset = 0;
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
      ends_in_newline = !in.eof();
      const std::uintmax_t start = offset;
      offset += line.size() + (ends_in_newline ? 1 : 0);
      try {
        take(nlohmann::json::parse(line));
      } catch (const std::exception& e) {
        if (in.peek() == std::char_traits<char>::eof()) {
          broken = Broken{start, e.what()};
        } else {
          past_.skipped.push_back(path.string() + ":" + std::to_string(number) + ": " + e.what());
        }
      }
    }
    return ends_in_newline;
  }

  RunLog::Past finish() && {
    std::vector<std::pair<std::size_t, Status>> open;
    for (auto& [id, o] : open_) open.emplace_back(o.first_seen, std::move(o.status));
    std::sort(open.begin(), open.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [seq, s] : open) {
      // An open request older than the remembered ones is remembered again: it is answered
      // FAILED, and a resend of it must hear so rather than run.
      if (!past_.requests.find(s.request_id)) past_.requests.remember(s.request_id, {s.state, s.step, std::nullopt});
      past_.unfinished.push_back(std::move(s));
    }
    past_.finished.assign(std::make_move_iterator(finished_.begin()), std::make_move_iterator(finished_.end()));
    return std::move(past_);
  }

 private:
  struct Open {
    std::size_t first_seen;
    Status status;
  };

  // The request's status as it stands, opened when this is the first line of it seen since it
  // ended (or ever).
  Status& open(const std::string& id) {
    auto [it, added] = open_.try_emplace(id, Open{next_++, Status{}});
    if (added) {
      it->second.status.request_id = id;
      if (const auto* seen = past_.requests.find(id)) {
        it->second.status.state = seen->state;
        it->second.status.step = seen->step;
      }
    }
    return it->second.status;
  }

  // A step count as the log writes it: a whole number from 0 up. nlohmann's get<int> would
  // convert 1e39 or -3.5 without a word (undefined for the first).
  static int step_count(const nlohmann::json& v) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > planner::kMaxStepLimit)
      throw std::runtime_error("a step of " + v.dump() + " is not a count of steps");
    return v.get<int>();
  }

  void take(const nlohmann::json& j) {
    const auto event = j.at("event").get<std::string>();
    // About a request id too long to be used (it was rejected), or a line too long to keep.
    if (event == "omitted" || (!j.contains("request_id") && j.contains("request_id_bytes"))) return;
    const auto id = j.at("request_id").get<std::string>();
    if (event == "request") {
      auto& s = open(id);
      s = Status{id, "", RequestState::accepted, 0, "", j.value("instruction", "")};
      past_.requests.remember(id, {s.state, s.step, std::nullopt});
    } else if (event == "status") {
      const auto state = parse_state(j.at("state").get<std::string>());
      if (!state) throw std::runtime_error("unknown state " + j.at("state").dump());
      auto& s = open(id);
      s.state = *state;
      s.step = step_count(j.at("step"));
      s.message = j.value("message", "");
      past_.requests.remember(id, {s.state, s.step, std::nullopt});
      if (is_final(*state)) {
        finished_.push_back(std::move(s));
        if (finished_.size() > kRetainedStatuses) finished_.pop_front();
        open_.erase(id);
      }
    } else if (event == "step") {
      auto& s = open(id);
      s.step = std::max(s.step, step_count(j.at("step").at("index")));
      past_.requests.remember(id, {s.state, s.step, std::nullopt});
    } else {
      throw std::runtime_error("unknown event '" + event + "'");
    }
  }

  RunLog::Past past_;
  std::map<std::string, Open> open_;  // by request id: those not final yet
  std::size_t next_ = 0;
  std::deque<Status> finished_;  // the last kRetainedStatuses
};

std::filesystem::path rotated(const std::filesystem::path& path, int k) {
  return path.string() + "." + std::to_string(k);
}

// Moves the bytes of `path` from `at` on to PATH.broken, and cuts them off.
void move_aside(const std::filesystem::path& path, std::uintmax_t at) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(at));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty() || bytes.back() != '\n') bytes += '\n';
  const auto aside = path.string() + ".broken";
  std::ofstream out(aside, std::ios::binary | std::ios::app);
  if (!out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) || !out.flush()) {
    throw std::runtime_error("cannot write " + aside + ": " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::resize_file(path, at, ec);
  if (ec) throw std::runtime_error("cannot cut the broken last line off " + path.string() + ": " + ec.message());
}

}  // namespace

RunLog::RunLog(const std::filesystem::path& dir, const std::string& robot_id, std::uintmax_t max_bytes,
               std::size_t remembered)
    : lock_(dir,
            "saycan serve of robot " + robot_id + " on host " + host_name() + ", pid " + std::to_string(::getpid())),
      path_(dir / (robot_id + ".jsonl")),
      max_bytes_(max_bytes),
      file_(nullptr, &std::fclose) {
  PastReader reader(remembered);
  std::optional<PastReader::Broken> broken;
  reader.read(rotated(path_, 1), broken);
  broken.reset();  // a rotated file was whole when it was rotated; a bad line there was skipped
  const bool ends_in_newline = reader.read(path_, broken);
  past_ = std::move(reader).finish();
  if (broken) {
    const auto size = std::filesystem::file_size(path_) - broken->at;
    move_aside(path_, broken->at);
    past_.moved_aside = "moved the broken last line of " + path_.string() + " (" + std::to_string(size) +
                        " bytes: " + broken->why + ") to " + path_.string() + ".broken";
  }
  open_file();
  // A last line that was whole but for its newline gets one; what follows starts on a line of its own.
  std::lock_guard lock(mutex_);
  if (!broken && !ends_in_newline) append("");
}

void RunLog::open_file() {
  file_.reset(std::fopen(path_.c_str(), "ab"));
  if (!file_) throw std::runtime_error("cannot open the run log " + path_.string() + ": " + std::strerror(errno));
  std::error_code ec;
  bytes_ = std::filesystem::file_size(path_, ec);
  carried_bytes_ = 0;
}

void RunLog::request(const Instruction& instruction) {
  nlohmann::json j{{"time", now_utc()}, {"event", "request"}};
  put(j, "request_id", instruction.request_id, kMaxRequestIdBytes);
  put(j, "instruction", instruction.text, planner::kMaxInstructionBytes);
  put(j, "mode", instruction.mode, kMaxLoggedModeBytes);
  j["step_limit"] = instruction.step_limit;
  const auto line = dumped(j, -1);
  std::lock_guard lock(mutex_);
  // Known as open before the line is written: a rotation that the line sets off carries it over.
  if (instruction.request_id.size() <= kMaxRequestIdBytes) open_[instruction.request_id] = {line, ""};
  append(line);
}

void RunLog::step(const std::string& request_id, const planner::StepRecord& step) {
  nlohmann::json j{{"time", now_utc()}, {"event", "step"}};
  put(j, "request_id", request_id, kMaxRequestIdBytes);
  j["step"] = planner::to_json(step);
  const auto line = dumped(j, -1);
  std::lock_guard lock(mutex_);
  append(line);
}

void RunLog::status(const Status& status) {
  const auto line = status_line(status);
  std::lock_guard lock(mutex_);
  // Updated before the line is written: a rotation it sets off carries a final request no more
  // (its final status stays in the file before), and an open one with this status.
  if (is_final(status.state)) open_.erase(status.request_id);
  else if (const auto it = open_.find(status.request_id); it != open_.end()) it->second.status_line = line;
  append(line);
}

void RunLog::append(const std::string& line) {
  std::string text = line;
  if (text.size() > kMaxLogLineBytes) {
    text = dumped(
        {{"time", now_utc()}, {"event", "omitted"}, {"line_bytes", line.size()}, {"line_fnv1a64", digest(line)}}, -1);
  }
  text += '\n';
  if (std::fwrite(text.data(), 1, text.size(), file_.get()) != text.size() || std::fflush(file_.get()) != 0) {
    throw std::runtime_error("cannot write the run log " + path_.string() + ": " + std::strerror(errno));
  }
  bytes_ += text.size();
  // A new file holds at least what it started with: rotated only once it has more.
  if (bytes_ >= max_bytes_ && bytes_ > carried_bytes_) rotate();
}

void RunLog::rotate() {
  file_.reset();
  std::error_code ec;
  for (int k = kRotatedLogsKept - 1; k >= 1; --k) {
    if (std::filesystem::exists(rotated(path_, k)))
      std::filesystem::rename(rotated(path_, k), rotated(path_, k + 1), ec);
  }
  std::filesystem::rename(path_, rotated(path_, 1), ec);
  if (ec) throw std::runtime_error("cannot rotate the run log " + path_.string() + ": " + ec.message());
  open_file();
  for (const auto& [id, open] : open_) {
    for (const auto* line : {&open.request_line, &open.status_line}) {
      if (line->empty()) continue;
      const std::string text = *line + "\n";
      if (std::fwrite(text.data(), 1, text.size(), file_.get()) != text.size()) {
        throw std::runtime_error("cannot write the run log " + path_.string() + ": " + std::strerror(errno));
      }
      bytes_ += text.size();
    }
  }
  if (std::fflush(file_.get()) != 0)
    throw std::runtime_error("cannot write the run log " + path_.string() + ": " + std::strerror(errno));
  carried_bytes_ = bytes_;
}

}  // namespace saycan::service
