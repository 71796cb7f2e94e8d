#include "dashboard/fleet.hpp"

#include "dashboard/world_layout.hpp"
#include "planner/run_html.hpp"
#include "planner/score_bars.hpp"
#include "planner/step_limit.hpp"
#include "service/message_json.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace saycan::dashboard {
namespace {

constexpr std::size_t kMaxRequestsPerRobot = 64;

// How a run ended, from its final status: the wire says FAILED both for a step limit and for
// nothing feasible, which the planner's message tells apart.
planner::RunEnd end_of(service::RequestState state, const std::string& message) {
  switch (state) {
    case service::RequestState::succeeded: return planner::RunEnd::done;
    case service::RequestState::canceled: return planner::RunEnd::canceled;
    case service::RequestState::rejected: return planner::RunEnd::refused;
    default:
      return message.rfind("cannot do this here", 0) == 0 ? planner::RunEnd::infeasible : planner::RunEnd::step_limit;
  }
}

// A request id as one segment of a path: any printable ASCII may be in one (a '/', a '?').
std::string path_segment(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.') {
      out += static_cast<char>(c);
    } else {
      char buffer[4];
      std::snprintf(buffer, sizeof buffer, "%%%02X", c);
      out += buffer;
    }
  }
  return out;
}

}  // namespace

Fleet::Robot& Fleet::robot(const std::string& robot_id) {
  auto [it, added] = robots_.try_emplace(robot_id);
  if (added) it->second.id = robot_id;
  return it->second;
}

Fleet::Request& Fleet::request(const std::string& request_id, const std::string& robot_id) {
  auto [it, added] = requests_.try_emplace(request_id);
  if (added) {
    it->second.id = request_id;
    it->second.robot_id = robot_id;
    auto& r = robot(robot_id);
    r.requests.push_back(request_id);
    if (r.requests.size() > kMaxRequestsPerRobot) {
      requests_.erase(r.requests.front());
      r.requests.pop_front();
    }
  }
  return it->second;
}

void Fleet::forget_old() {
  while (!finished_.empty() && (finished_.size() > kMaxFinishedRequests || finished_steps_ > kMaxFinishedSteps)) {
    const auto it = requests_.find(finished_.front());
    finished_.pop_front();
    if (it == requests_.end()) continue;
    finished_steps_ -= std::min(finished_steps_, it->second.run.steps.size());
    if (auto r = robots_.find(it->second.robot_id); r != robots_.end()) std::erase(r->second.requests, it->first);
    requests_.erase(it);
  }
}

Events Fleet::on_skills(const service::SkillList& skills) {
  if (!has_robot(skills.robot_id) && robots_.size() >= kMaxRobots) return {};
  auto& r = robot(skills.robot_id);
  r.skills = skills.skills.size();
  return {robot_event(r)};
}

Events Fleet::on_sent(const service::Instruction& instruction) {
  auto& q = request(instruction.request_id, instruction.robot_id);
  q.run.instruction = instruction.text;
  return {robot_event(robot(instruction.robot_id))};
}

Events Fleet::on_cancel_refused(const std::string& request_id, const std::string& reason) {
  const auto it = requests_.find(request_id);
  if (it == requests_.end()) return {};
  it->second.message = "not canceled: " + reason;
  return {robot_event(robot(it->second.robot_id))};
}

Events Fleet::on_status(const service::Status& status) {
  if (!has_robot(status.robot_id) && robots_.size() >= kMaxRobots) return {};
  auto& q = request(status.request_id, status.robot_id);
  auto& r = robot(status.robot_id);
  if (q.finished) return {};  // a late copy of what it already ended with
  q.heard = true;
  q.state = service::state_name(status.state);
  q.message = status.message;
  if (!status.instruction.empty()) q.run.instruction = status.instruction;
  if (status.state == service::RequestState::running && q.run.steps.empty() && r.world) {
    q.run.start = r.world->base;
    q.start_layout = world_layout(scene_, r.world->state, r.world->base);
  }
  if (service::is_final(status.state)) {
    q.finished = true;
    q.run.end = end_of(status.state, status.message);
    q.run.message = status.message;
    if (r.world) q.run.final_state = r.world->state;
    finished_.push_back(q.id);
    finished_steps_ += q.run.steps.size();
    forget_old();
  }
  return {robot_event(r)};
}

Events Fleet::on_score_table(const service::ScoreTable& table) {
  if (!has_robot(table.robot_id) && robots_.size() >= kMaxRobots) return {};
  auto& q = request(table.request_id, table.robot_id);
  auto& r = robot(table.robot_id);
  // A request's last table may come after its final status: the client takes statuses first.
  if (table.step.index < 1 || table.step.index > planner::kMaxStepLimit) return {};
  q.run.mode = table.mode;
  auto& steps = q.run.steps;
  if (!steps.empty() && table.step.index <= steps.back().index) return {};  // heard already
  if (steps.empty() && r.world && q.state != "RUNNING") {
    // Joined in the middle of a run whose RUNNING status came before us.
    q.run.start = r.world->base;
    q.start_layout = world_layout(scene_, r.world->state, r.world->base);
  }
  steps.push_back(table.step);
  if (r.world) steps.back().base = r.world->base;  // until the world after the step comes
  if (q.finished) {
    ++finished_steps_;
    forget_old();
    if (requests_.count(table.request_id) == 0) return {};
  }
  r.latest_table = q.id;
  Events out;
  if (auto t = table_event(r)) out.push_back(std::move(*t));
  out.push_back(robot_event(r));
  return out;
}

Events Fleet::on_world(const service::World& world) {
  if (!has_robot(world.robot_id) && robots_.size() >= kMaxRobots) return {};
  auto& r = robot(world.robot_id);
  r.world = world;
  // The service publishes its world right after each step's table: where that step left the base.
  // It may come after the request's final status (the client takes statuses first).
  if (const auto it = requests_.find(r.latest_table); it != requests_.end() && !it->second.run.steps.empty()) {
    it->second.run.steps.back().base = world.base;
    if (it->second.finished) it->second.run.final_state = world.state;
  }
  Events out;
  if (auto w = world_event(r)) out.push_back(std::move(*w));
  return out;
}

Events Fleet::on_gone(const std::string& robot_id) {
  const auto it = robots_.find(robot_id);
  if (it == robots_.end()) return {};
  for (const auto& id : it->second.requests) requests_.erase(id);
  std::erase_if(finished_, [&](const std::string& id) { return requests_.count(id) == 0; });
  finished_steps_ = 0;
  for (const auto& id : finished_) finished_steps_ += requests_.at(id).run.steps.size();
  robots_.erase(it);
  return {{"gone", {{"robot_id", robot_id}}}};
}

std::optional<std::string> Fleet::robot_of(const std::string& request_id) const {
  const auto it = requests_.find(request_id);
  if (it == requests_.end()) return std::nullopt;
  return it->second.robot_id;
}

bool Fleet::heard_of(const std::string& request_id) const {
  const auto it = requests_.find(request_id);
  return it != requests_.end() && it->second.heard;
}

nlohmann::json Fleet::request_json(const Request& q) const {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : q.run.steps)
    steps.push_back({{"index", s.index}, {"skill", s.chosen}, {"ok", s.ok}, {"reason", s.reason}});
  nlohmann::json j = {{"request_id", q.id},       {"robot_id", q.robot_id}, {"instruction", q.run.instruction},
                      {"state", q.state},         {"message", q.message},   {"finished", q.finished},
                      {"steps", std::move(steps)}};
  if (q.finished) j["report"] = "/requests/" + path_segment(q.id) + "/report";
  return j;
}

nlohmann::json Fleet::robot_json(const Robot& r) const {
  nlohmann::json current = nullptr, recent = nlohmann::json::array();
  int queued = 0;
  for (auto it = r.requests.rbegin(); it != r.requests.rend(); ++it) {
    const auto& q = requests_.at(*it);
    if (q.state == "RUNNING") current = request_json(q);
    if (q.state == "ACCEPTED") ++queued;
    if (recent.size() < kRecentRequestsShown) recent.push_back(request_json(q));
  }
  return {{"robot_id", r.id},
          {"skills", r.skills},
          {"state", current.is_null() ? "idle" : "running"},
          {"queue", queued},
          {"current", current},
          {"requests", std::move(recent)},
          {"world", r.world ? service::to_json(*r.world) : nlohmann::json(nullptr)}};
}

Event Fleet::robot_event(const Robot& r) const { return {"robot", robot_json(r)}; }

std::optional<Event> Fleet::table_event(const Robot& r) const {
  const auto it = requests_.find(r.latest_table);
  if (it == requests_.end() || it->second.run.steps.empty()) return std::nullopt;
  const auto& q = it->second;
  const service::ScoreTable table{q.id, r.id, q.run.mode, q.run.steps.back()};
  return Event{"table",
               {{"robot_id", r.id},
                {"request_id", q.id},
                {"table", service::to_json(table)},
                {"html", planner::score_bars(table.step)}}};
}

std::optional<Event> Fleet::world_event(const Robot& r) const {
  if (!r.world) return std::nullopt;
  // The path shown is that of the robot's latest request with steps, from where it began.
  planner::RunResult empty;
  empty.start = r.world->base;
  const auto it = requests_.find(r.latest_table);
  const planner::RunResult& run = it == requests_.end() ? empty : it->second.run;
  const auto layout = world_layout(scene_, r.world->state, r.world->base);
  return Event{"world",
               {{"robot_id", r.id},
                {"world", service::to_json(*r.world)},
                {"svg", planner::kitchen_drawing(scene_, layout, run)}}};
}

nlohmann::json Fleet::robots_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [id, r] : robots_) list.push_back(robot_json(r));
  return {{"robots", std::move(list)}};
}

Events Fleet::snapshot() const {
  Events out;
  for (const auto& [id, r] : robots_) {
    out.push_back(robot_event(r));
    if (auto t = table_event(r)) out.push_back(std::move(*t));
    if (auto w = world_event(r)) out.push_back(std::move(*w));
  }
  return out;
}

std::optional<std::string> Fleet::report(const std::string& request_id) const {
  const auto it = requests_.find(request_id);
  if (it == requests_.end()) return std::nullopt;
  return planner::run_html(it->second.run, scene_, it->second.start_layout);
}

}  // namespace saycan::dashboard
