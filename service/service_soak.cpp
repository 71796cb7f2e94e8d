#include "service/service_soak.hpp"

#include "planner/instruction.hpp"
#include "planner/step_limit.hpp"
#include "service/request_id.hpp"
#include "service/send_instruction.hpp"
#include "service/serve_process.hpp"
#include "service/service_client.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <array>
#include <atomic>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <thread>

namespace saycan::service {
namespace {

using namespace std::chrono_literals;
using Clock = ServiceClient::Clock;

constexpr auto kCancelEvery = 1s;
constexpr auto kWarmUp = 5s;  // the first memory sample: the model loaded, a few runs done
constexpr auto kDuplicateGrace = 300ms;
constexpr int kBurstPastQueue = 4;  // a burst is this many more than the queue holds

enum class Kind { valid, invalid, cancel, duplicate, burst };

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::valid: return "valid";
    case Kind::invalid: return "invalid";
    case Kind::cancel: return "cancel";
    case Kind::duplicate: return "duplicate";
    case Kind::burst: return "burst";
  }
  return "?";
}

constexpr std::array<const char*, 5> kTexts = {"go to the table", "bring me a snack", "find the apple", "I am thirsty",
                                               "throw away the coke can"};

// One of the ways an instruction is refused: each is answered REJECTED.
Instruction invalid_instruction(std::mt19937_64& rng, const std::string& robot) {
  Instruction in{new_request_id(), robot, "go to the table", "", 1};
  switch (rng() % 6) {
    case 0: in.text = ""; break;
    case 1: in.text = std::string(planner::kMaxInstructionBytes + 1 + rng() % 10000, 'a'); break;
    case 2: in.text = "bring me \xff\xfe"; break;
    case 3: in.mode = "fastest"; break;
    case 4: in.step_limit = planner::kMaxStepLimit + 1; break;
    default: in.step_limit = -1; break;
  }
  return in;
}

double rss_mb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0.0;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(1 << 20, '\n');
  }
  return 0.0;
}

// What was heard of every request, by any client, across restarts.
class Ledger {
 public:
  void sent(const std::string& id, Kind kind) {
    std::lock_guard lock(mutex_);
    entries_.try_emplace(id, Entry{kind, {}, std::nullopt});
  }
  void heard(const Status& s) {
    if (!is_final(s.state)) return;
    std::lock_guard lock(mutex_);
    const auto it = entries_.find(s.request_id);
    if (it == entries_.end()) return;  // a request of an earlier soak on the domain
    it->second.finals.insert(s.state);
    if (!it->second.first) it->second.first = s.state;
  }

  struct Entry {
    Kind kind;
    std::set<RequestState> finals;  // the different final states heard
    std::optional<RequestState> first;
  };
  std::map<std::string, Entry> entries() const {
    std::lock_guard lock(mutex_);
    return entries_;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

class SoakClient {
 public:
  SoakClient(int index, const SoakOptions& options, const std::string& robot, Ledger& ledger, std::atomic<int>& sent)
      : options_(options),
        robot_(robot),
        ledger_(ledger),
        sent_(sent),
        client_(options.domain),
        rng_(options.seed * 7919 + static_cast<unsigned>(index)) {
    handlers_.status = [this](const Status& s) {
      ledger_.heard(s);
      const auto it = pending_.find(s.request_id);
      if (it == pending_.end()) return;
      it->second.answered = true;
      it->second.final = it->second.final || is_final(s.state);
    };
  }

  void run(Clock::time_point end) {
    while (Clock::now() < end) {
      const auto roll = rng_() % 100;
      const Kind kind = roll < 50   ? Kind::valid
                        : roll < 70 ? Kind::invalid
                        : roll < 80 ? Kind::cancel
                        : roll < 92 ? Kind::duplicate
                                    : Kind::burst;
      std::vector<Instruction> batch;
      if (kind == Kind::invalid) {
        batch.push_back(invalid_instruction(rng_, robot_));
      } else {
        const int n = kind == Kind::burst ? options_.queue + kBurstPastQueue : 1;
        for (int i = 0; i < n; ++i) {
          const int steps = kind == Kind::cancel ? 3 : 1 + static_cast<int>(rng_() % 2);
          batch.push_back({new_request_id(), robot_, kTexts[rng_() % kTexts.size()],
                           kind == Kind::cancel ? "affordance-only" : "", steps});
        }
      }
      follow(batch, kind);
    }
  }

 private:
  struct Pending {
    Instruction instruction;
    bool answered = false, final = false;
    Clock::time_point sent{}, canceled{};
  };

  // A write fails when the service was killed with samples unacknowledged: sent again later.
  template <class Message> void try_send(const Message& m) {
    try {
      if constexpr (std::is_same_v<Message, Instruction>) client_.send(m);
      else client_.cancel(m);
    } catch (const std::exception&) {
    }
  }

  void follow(const std::vector<Instruction>& batch, Kind kind) {
    pending_.clear();
    for (const auto& in : batch) {
      ledger_.sent(in.request_id, kind);
      ++sent_;
      try_send(in);
      pending_[in.request_id] = Pending{in, false, false, Clock::now(), {}};
    }
    const auto deadline = Clock::now() + options_.timeout;
    const auto open = [&] {
      for (const auto& [id, p] : pending_) {
        if (!p.final) return true;
      }
      return false;
    };
    while (open() && Clock::now() < deadline) {
      const auto now = Clock::now();
      for (auto& [id, p] : pending_) {
        if (!p.answered && now - p.sent >= kResendEvery) {
          try_send(p.instruction);
          p.sent = now;
        }
        if (kind == Kind::cancel && p.answered && !p.final && now - p.canceled >= kCancelEvery) {
          try_send(CancelRequest{id, robot_});
          p.canceled = now;
        }
      }
      client_.poll(now + 50ms, handlers_);
    }
    if (kind == Kind::duplicate) {
      // The same request id once more, after its end: it must not run again.
      try_send(batch.front());
      const auto grace = Clock::now() + kDuplicateGrace;
      while (Clock::now() < grace) client_.poll(grace, handlers_);
    }
  }

  const SoakOptions& options_;
  std::string robot_;
  Ledger& ledger_;
  std::atomic<int>& sent_;
  ServiceClient client_;
  std::mt19937_64 rng_;
  ServiceClient::Handlers handlers_;
  std::map<std::string, Pending> pending_;
};

// Final statuses per request id in the run log and its rotated files.
std::map<std::string, int> logged_finals(const std::filesystem::path& dir, const std::string& robot) {
  std::map<std::string, int> out;
  const auto base = dir / (robot + ".jsonl");
  std::vector<std::filesystem::path> files = {base};
  for (int k = 1; k <= 4; ++k) files.push_back(base.string() + "." + std::to_string(k));
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
      const auto j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || j.value("event", "") != "status" || !j.contains("request_id")) continue;
      const auto state = parse_state(j.value("state", ""));
      if (state && is_final(*state)) ++out[j.at("request_id").get<std::string>()];
    }
  }
  return out;
}

}  // namespace

SoakResult run_soak(const SoakOptions& options) {
  SoakResult result;
  const std::string robot = "soak-" + std::to_string(::getpid());
  std::vector<std::string> serve_options = {
      "--domain", std::to_string(options.domain), "--robot-id",   robot, "--log", options.log_dir.string(),
      "--queue",  std::to_string(options.queue),  "--log-max-mb", "4096"};
  serve_options.insert(serve_options.end(), options.serve_options.begin(), options.serve_options.end());
  std::optional<ServeProcess> serve;
  serve.emplace(options.saycan, serve_options);

  Ledger ledger;
  std::atomic<int> sent{0};
  std::atomic<int> running{options.clients};
  const auto began = Clock::now();
  const auto end = began + options.duration;
  std::vector<std::thread> clients;
  for (int c = 0; c < options.clients; ++c) {
    clients.emplace_back([&, c] {
      SoakClient client(c, options, robot, ledger, sent);
      client.run(end);
      --running;
    });
  }

  // The supervisor: memory every second, a kill and a restart every restart_every requests.
  // A restarted service starts small again, so growth is measured between the first and the
  // last service that each served a whole period, just before their kills: what a later one
  // keeps more of, from the longer log it read, shows there. The service running at the end
  // has served less than a period, and may have just started.
  int next_restart = options.restart_every;
  auto next_sample = began + kWarmUp;
  std::optional<double> rss_start, rss_last_kill;
  const auto sample = [&] {
    const double rss = rss_mb(serve->pid());
    result.rss_max_mb = std::max(result.rss_max_mb, rss);
    return rss;
  };
  while (running > 0) {
    const auto now = Clock::now();
    if (now >= next_sample) {
      const double rss = sample();
      if (!rss_start && options.restart_every == 0) rss_start = rss;
      next_sample = now + 1s;
    }
    if (options.restart_every > 0 && now < end && sent >= next_restart) {
      const double rss = sample();
      if (!rss_start) rss_start = rss;
      rss_last_kill = rss;
      serve->kill();
      ++result.restarts;
      serve.emplace(options.saycan, serve_options);
      next_restart = sent + options.restart_every;
    }
    std::this_thread::sleep_for(50ms);
  }
  for (auto& t : clients) t.join();
  result.wall_s = std::chrono::duration<double>(Clock::now() - began).count();
  const double at_end = sample();
  result.rss_end_mb = rss_last_kill.value_or(at_end);
  result.rss_start_mb = rss_start.value_or(at_end);
  serve->stop();

  const auto finals = logged_finals(options.log_dir, robot);
  for (const auto& entry : ledger.entries()) {
    // Named, not bound: a lambda below captures them.
    const auto& id = entry.first;
    const auto& e = entry.second;
    ++result.requests;
    ++result.kinds[kind_name(e.kind)];
    const auto logged = finals.find(id);
    const int n = logged == finals.end() ? 0 : logged->second;
    ++result.logged_finals_per_request[n];
    if (e.first) ++result.final_states[state_name(*e.first)];
    const auto note = [&](const std::string& what) {
      if (result.problems.size() < 10) result.problems.push_back(id + " (" + kind_name(e.kind) + "): " + what);
    };
    if (e.finals.empty()) {
      ++result.lost;
      note("no final status heard, " + std::to_string(n) + " in the log");
    } else if (e.finals.size() > 1 || n > 1) {
      ++result.duplicated;
      note(std::to_string(e.finals.size()) + " different final states heard, " + std::to_string(n) +
           " final statuses in the log");
    }
  }
  return result;
}

}  // namespace saycan::service
