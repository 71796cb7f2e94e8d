#include "service/message_json.hpp"

#include "planner/run_json.hpp"

namespace saycan::service {

nlohmann::json to_json(const Status& s) {
  return {{"request_id", s.request_id}, {"robot_id", s.robot_id},      {"state", state_name(s.state)}, {"step", s.step},
          {"message", s.message},       {"instruction", s.instruction}};
}

nlohmann::json to_json(const ScoreTable& t) {
  auto step = planner::to_json(t.step);
  step.erase("base");
  return {{"request_id", t.request_id},
          {"robot_id", t.robot_id},
          {"mode", planner::mode_name(t.mode)},
          {"step", std::move(step)}};
}

nlohmann::json to_json(const SkillList& list) {
  nlohmann::json skills = nlohmann::json::array();
  for (const auto& k : list.skills) skills.push_back({{"text", k.text}, {"family", k.family}, {"origin", k.origin}});
  return {{"robot_id", list.robot_id}, {"skills", std::move(skills)}};
}

nlohmann::json to_json(const World& w) {
  auto j = w.state.to_json();
  j["robot_id"] = w.robot_id;
  j["base"] = {w.base.x, w.base.y, w.base.theta};
  return j;
}

std::string dumped(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace saycan::service
