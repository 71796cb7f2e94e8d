// The robots of a DDS domain as the dashboard shows them, built from what their services
// publish: each robot's skills, world and requests (the running one, the queued ones, the
// past ones with their steps). Each change comes back as the events that tell a browser of it.
// Not thread-safe: FleetLink holds it under its lock.
#pragma once

#include "planner/kitchen_drawing.hpp"
#include "planner/run_result.hpp"
#include "service/messages.hpp"
#include "sim/scene.hpp"

#include <nlohmann/json.hpp>

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace saycan::dashboard {

struct Event {
  std::string name;  // "robot", "table", "world", "gone"
  nlohmann::json data;
};
using Events = std::vector<Event>;

// What the dashboard keeps, so that a busy domain cannot make it grow without bound.
inline constexpr std::size_t kMaxRobots = 64;
inline constexpr std::size_t kMaxFinishedRequests = 200;  // over every robot, the oldest forgotten first
inline constexpr std::size_t kMaxFinishedSteps = 2000;    // the steps of those, likewise
inline constexpr std::size_t kRecentRequestsShown = 10;   // per robot, in its event

class Fleet {
 public:
  explicit Fleet(const sim::Scene& scene) : scene_(scene) {}

  Events on_skills(const service::SkillList& skills);
  Events on_status(const service::Status& status);
  Events on_score_table(const service::ScoreTable& table);
  Events on_world(const service::World& world);
  Events on_gone(const std::string& robot_id);
  // An instruction the dashboard sent, before its service answers.
  Events on_sent(const service::Instruction& instruction);
  // A cancel that this identity may not write.
  Events on_cancel_refused(const std::string& request_id, const std::string& reason);

  bool has_robot(const std::string& robot_id) const { return robots_.count(robot_id) != 0; }
  // The robot a request is for, when it is one the dashboard knows of.
  std::optional<std::string> robot_of(const std::string& request_id) const;
  bool heard_of(const std::string& request_id) const;

  // Every robot's current state, as `GET /api/robots` answers.
  nlohmann::json robots_json() const;
  // The events that bring a new browser up to date.
  Events snapshot() const;
  // A request's report, the same page `saycan run --html` writes; none when it is unknown.
  std::optional<std::string> report(const std::string& request_id) const;

 private:
  struct Request {
    std::string id, robot_id;
    std::string state = "SENT";  // until its service answers: then the wire's state names
    std::string message;
    bool heard = false, finished = false;
    planner::RunResult run;  // the instruction, the steps (with the base after each), the start
    planner::KitchenLayout start_layout;
  };
  struct Robot {
    std::string id;
    std::size_t skills = 0;
    std::optional<service::World> world;
    std::deque<std::string> requests;  // ids, oldest first
    std::string latest_table;          // the request of the latest score table
  };

  Robot& robot(const std::string& robot_id);
  Request& request(const std::string& request_id, const std::string& robot_id);
  void forget_old();
  nlohmann::json robot_json(const Robot& robot) const;
  nlohmann::json request_json(const Request& request) const;
  Event robot_event(const Robot& robot) const;
  std::optional<Event> table_event(const Robot& robot) const;
  std::optional<Event> world_event(const Robot& robot) const;

  const sim::Scene& scene_;
  std::map<std::string, Robot> robots_;
  std::map<std::string, Request> requests_;
  std::deque<std::string> finished_;  // finished request ids, oldest first
  std::size_t finished_steps_ = 0;
};

}  // namespace saycan::dashboard
