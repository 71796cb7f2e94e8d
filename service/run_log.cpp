#include "service/run_log.hpp"

#include "planner/run_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <stdexcept>

namespace saycan::service {
namespace {

std::string now_utc() {
  const auto now = std::chrono::system_clock::now();
  const auto t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour,
                tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

// The requests a log holds and each one's last status, in order.
RunLog::Past read_past(const std::filesystem::path& path, bool& ends_in_newline) {
  RunLog::Past past;
  ends_in_newline = true;
  std::ifstream in(path, std::ios::binary);
  if (!in) return past;
  std::map<std::string, Status> last;  // by request id
  std::vector<std::string> order;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    ends_in_newline = !in.eof();
    const auto where = path.string() + ":" + std::to_string(number) + ": ";
    try {
      const auto j = nlohmann::json::parse(line);
      const auto id = j.at("request_id").get<std::string>();
      const auto event = j.at("event").get<std::string>();
      if (event == "request") {
        if (!last.count(id)) order.push_back(id);
        last[id] = Status{id, "", RequestState::accepted, 0, "", j.at("instruction").get<std::string>()};
      } else if (event == "status") {
        const auto state = parse_state(j.at("state").get<std::string>());
        if (!state) throw std::runtime_error("unknown state " + j.at("state").dump());
        if (!last.count(id)) order.push_back(id);
        auto& s = last[id];
        s.request_id = id;
        s.state = *state;
        s.step = j.at("step").get<int>();
        s.message = j.at("message").get<std::string>();
        if (is_final(*state)) past.finished.push_back(s);
      } else if (event == "step") {
        if (!last.count(id)) order.push_back(id);
        auto& s = last[id];
        s.request_id = id;
        s.step = std::max(s.step, j.at("step").at("index").get<int>());
      } else {
        throw std::runtime_error("unknown event '" + event + "'");
      }
    } catch (const std::exception& e) {
      past.skipped.push_back(where + e.what());
    }
  }
  for (const auto& id : order) {
    past.request_ids.push_back(id);
    if (!is_final(last[id].state)) past.unfinished.push_back(last[id]);
  }
  return past;
}

}  // namespace

RunLog::RunLog(const std::filesystem::path& dir, const std::string& robot_id)
    : path_(dir / (robot_id + ".jsonl")), file_(nullptr, &std::fclose) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot make the log directory " + dir.string() + ": " + ec.message());
  bool ends_in_newline = true;
  past_ = read_past(path_, ends_in_newline);
  file_.reset(std::fopen(path_.c_str(), "ab"));
  if (!file_) throw std::runtime_error("cannot open the run log " + path_.string() + ": " + std::strerror(errno));
  // A line cut short by a kill is left as it is; what follows starts on a line of its own.
  if (!ends_in_newline) append("");
}

void RunLog::request(const Instruction& instruction) {
  append(nlohmann::json{{"time", now_utc()},
                        {"event", "request"},
                        {"request_id", instruction.request_id},
                        {"instruction", instruction.text},
                        {"mode", instruction.mode},
                        {"step_limit", instruction.step_limit}}
             .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

void RunLog::step(const std::string& request_id, const planner::StepRecord& step) {
  append(nlohmann::json{{"time", now_utc()}, {"event", "step"}, {"request_id", request_id}, {"step", planner::to_json(step)}}.dump());
}

void RunLog::status(const Status& status) {
  append(nlohmann::json{{"time", now_utc()},
                        {"event", "status"},
                        {"request_id", status.request_id},
                        {"state", state_name(status.state)},
                        {"step", status.step},
                        {"message", status.message}}
             .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

void RunLog::append(const std::string& line) {
  std::lock_guard lock(mutex_);
  const std::string text = line + "\n";
  if (std::fwrite(text.data(), 1, text.size(), file_.get()) != text.size() || std::fflush(file_.get()) != 0) {
    throw std::runtime_error("cannot write the run log " + path_.string() + ": " + std::strerror(errno));
  }
}

}  // namespace saycan::service
