// What the service's integration tests share: the saycan binary and the model it serves with,
// `saycan serve` processes on the test's own domain, and a client that records every status
// and score table it hears, per request.
#pragma once

#include "service/messages.hpp"
#include "service/request_id.hpp"
#include "service/serve_process.hpp"
#include "service/service_client.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace saycan::service::test {

using namespace std::chrono_literals;
using Clock = ServiceClient::Clock;

// The language model the services load: $SAYCAN_TEST_MODEL, else the shipped one.
inline std::filesystem::path test_model() {
  if (const char* m = std::getenv("SAYCAN_TEST_MODEL"); m != nullptr && *m != '\0') return m;
  return std::filesystem::path(SAYCAN_MODELS_DIR) / "saycan-lm.gguf";
}

// A robot id no other run of the same test (another build's, at the same time) uses.
inline std::string robot_id(const std::string& name) { return name + "-" + std::to_string(::getpid()); }

inline std::vector<std::string> serve_options(dds_domainid_t domain, const std::string& robot,
                                              std::vector<std::string> extra = {}) {
  std::vector<std::string> o = {"--domain", std::to_string(domain), "--robot-id", robot,
                                "--model",  test_model().string()};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

// `saycan ARGS...`, for saycan::test::run.
inline std::vector<std::string> saycan(std::vector<std::string> args) {
  args.insert(args.begin(), SAYCAN_BINARY);
  return args;
}

inline ServeProcess serve(dds_domainid_t domain, const std::string& robot, std::vector<std::string> extra = {}) {
  return ServeProcess(SAYCAN_BINARY, serve_options(domain, robot, std::move(extra)));
}

// Skips the test when there is no model to serve with.
#define SAYCAN_REQUIRE_MODEL()                                                                                        \
  do {                                                                                                                \
    if (!std::filesystem::exists(::saycan::service::test::test_model())) {                                            \
      GTEST_SKIP() << "no language model at " << ::saycan::service::test::test_model() << " (set SAYCAN_TEST_MODEL)"; \
    }                                                                                                                 \
  } while (false)

// A client that keeps everything it hears.
class Recorder {
 public:
  explicit Recorder(dds_domainid_t domain, const std::optional<SecurityIdentity>& security = std::nullopt)
      : client_(domain, security) {
    handlers_.status = [this](const Status& s) { statuses_[s.request_id].push_back(s); };
    handlers_.score_table = [this](const ScoreTable& t) { tables_[t.request_id].push_back(t); };
    handlers_.skills = [this](const SkillList& l) { skills_[l.robot_id] = l; };
    handlers_.world = [this](const World& w) { worlds_[w.robot_id] = w; };
  }

  ServiceClient& client() { return client_; }

  // Waits until the robot's service is known and matched.
  bool find(const std::string& robot, std::chrono::milliseconds timeout = 10s) {
    return until([&] { return client_.has_service(robot) && client_.services_matched() > 0; }, timeout);
  }
  // Sends an instruction of a new request id until the service answers; returns the id.
  std::string send(const std::string& robot, const std::string& text, int step_limit = 0,
                   const std::string& mode = "") {
    const Instruction i{new_request_id(), robot, text, mode, step_limit};
    submit(i);
    return i.request_id;
  }
  // A sample sent the moment a service is discovered can miss it (it had not matched this
  // client yet): sent again, as `saycan send` does, until answered. The service runs an id once.
  void submit(const Instruction& i) {
    for (int k = 0; k < 20 && statuses(i.request_id).empty(); ++k) {
      client_.send(i);
      until([&] { return !statuses(i.request_id).empty(); }, 500ms);
    }
  }
  // Cancels until the request's final status arrives.
  void cancel(const std::string& id, const std::string& robot) {
    for (int k = 0; k < 20 && !final(id); ++k) {
      client_.cancel({id, robot});
      until([&] { return final(id).has_value(); }, 500ms);
    }
  }
  bool until(const std::function<bool()>& done, std::chrono::milliseconds timeout = 10s) {
    return client_.poll_until(done, Clock::now() + timeout, handlers_);
  }
  // Polls for `time` whatever comes.
  void listen(std::chrono::milliseconds time) {
    const auto end = Clock::now() + time;
    while (Clock::now() < end) client_.poll(end, handlers_);
  }

  std::optional<Status> final(const std::string& id) const {
    const auto it = statuses_.find(id);
    if (it == statuses_.end()) return std::nullopt;
    for (const auto& s : it->second) {
      if (is_final(s.state)) return s;
    }
    return std::nullopt;
  }
  // Waits for the request's final status: a run under the sanitizers on a loaded machine can take
  // tens of seconds.
  Status wait_final(const std::string& id, std::chrono::milliseconds timeout = 90s) {
    until([&] { return final(id).has_value(); }, timeout);
    const auto f = final(id);
    if (!f) throw std::runtime_error("no final status for " + id);
    return *f;
  }
  bool has_state(const std::string& id, RequestState state) const {
    for (const auto& s : statuses(id)) {
      if (s.state == state) return true;
    }
    return false;
  }
  std::vector<Status> statuses(const std::string& id) const {
    const auto it = statuses_.find(id);
    return it == statuses_.end() ? std::vector<Status>{} : it->second;
  }
  std::vector<ScoreTable> tables(const std::string& id) const {
    const auto it = tables_.find(id);
    return it == tables_.end() ? std::vector<ScoreTable>{} : it->second;
  }
  int finals(const std::string& id) const {
    int n = 0;
    for (const auto& s : statuses(id)) n += is_final(s.state) ? 1 : 0;
    return n;
  }
  const std::map<std::string, SkillList>& skills() const { return skills_; }
  const std::map<std::string, World>& worlds() const { return worlds_; }

 private:
  ServiceClient client_;
  ServiceClient::Handlers handlers_;
  std::map<std::string, std::vector<Status>> statuses_;
  std::map<std::string, std::vector<ScoreTable>> tables_;
  std::map<std::string, SkillList> skills_;
  std::map<std::string, World> worlds_;
};

}  // namespace saycan::service::test
