#include "service/wire.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace saycan::service {
namespace {

// The C types hold non-const char*; a write only reads them.
char* c_str(const std::string& s) { return const_cast<char*>(s.c_str()); }

// A received string: DDS gives "" for an empty one, but a sample built by other code might
// leave a null.
std::string text(const char* s) { return s != nullptr ? std::string(s) : std::string(); }

template <class Sequence, class Element> Sequence sequence_of(std::vector<Element>& elements) {
  Sequence seq{};
  seq._maximum = seq._length = static_cast<std::uint32_t>(elements.size());
  seq._buffer = elements.data();
  seq._release = false;
  return seq;
}

// The service's keyed types and the keyless ones of its ROS 2 topics (idl/ros2/saycan_msgs.idl)
// have the same fields but robot_id, which a ROS 2 topic holds in its name: one conversion
// serves both.
template <class Sample> void set_robot_id(Sample& s, const std::string& robot_id) {
  if constexpr (requires { s.robot_id; }) s.robot_id = c_str(robot_id);
}

template <class Sequence> using Element = std::remove_pointer_t<decltype(Sequence::_buffer)>;

template <class Sample> Sample status_sample(const Status& m, const std::string& state) {
  Sample s{};
  s.request_id = c_str(m.request_id);
  set_robot_id(s, m.robot_id);
  s.state = c_str(state);
  s.step = m.step;
  s.message = c_str(m.message);
  s.instruction = c_str(m.instruction);
  return s;
}

// A command that names nothing but its request and its robot (a cancel, a reload).
template <class Sample, class Message> void write_command(const dds::Writer<Sample>& writer, const Message& m) {
  Sample s{};
  s.request_id = c_str(m.request_id);
  s.robot_id = c_str(m.robot_id);
  writer.write(s);
}

template <class Sample> void write_status(const dds::Writer<Sample>& writer, const Status& m) {
  const std::string state = state_name(m.state);
  writer.write(status_sample<Sample>(m, state));
}

template <class Sample> void write_score_table(const dds::Writer<Sample>& writer, const ScoreTable& m) {
  using Rows = decltype(Sample::rows);
  std::vector<Element<Rows>> rows;
  rows.reserve(m.step.rows.size());
  for (const auto& r : m.step.rows)
    rows.push_back({c_str(r.skill), r.lm, r.affordance, r.combined, r.rank, r.excluded});
  const std::string mode = planner::mode_name(m.mode);
  Sample s{};
  s.request_id = c_str(m.request_id);
  set_robot_id(s, m.robot_id);
  s.step = m.step.index;
  s.mode = c_str(mode);
  s.rows = sequence_of<Rows>(rows);
  s.chosen = c_str(m.step.chosen);
  s.ok = m.step.ok;
  s.reason = c_str(m.step.reason);
  s.decision_ms = m.step.decision_ms;
  s.duration_s = m.step.duration_s;
  writer.write(s);
}

template <class Sample> void write_skills(const dds::Writer<Sample>& writer, const SkillList& m) {
  using Skills = decltype(Sample::skills);
  std::vector<Element<Skills>> skills;
  skills.reserve(m.skills.size());
  for (const auto& k : m.skills) skills.push_back({c_str(k.text), c_str(k.family), c_str(k.origin)});
  Sample s{};
  set_robot_id(s, m.robot_id);
  s.skills = sequence_of<Skills>(skills);
  writer.write(s);
}

template <class Sample> void write_world(const dds::Writer<Sample>& writer, const World& m) {
  using Drawers = decltype(Sample::drawers);
  using Objects = decltype(Sample::objects);
  std::vector<Element<Drawers>> drawers;
  for (const auto& [name, open] : m.state.drawers_open) drawers.push_back({c_str(name), open});
  std::vector<Element<Objects>> objects;
  for (const auto& [object, place] : m.state.objects) objects.push_back({c_str(object), c_str(place)});
  const std::string robot_at = m.state.robot_at.value_or("");
  const std::string holding = m.state.holding.value_or("");
  Sample s{};
  set_robot_id(s, m.robot_id);
  s.robot_at = c_str(robot_at);
  s.holding = c_str(holding);
  s.base_x = m.base.x;
  s.base_y = m.base.y;
  s.base_theta = m.base.theta;
  s.drawers = sequence_of<Drawers>(drawers);
  s.objects = sequence_of<Objects>(objects);
  writer.write(s);
}

template <class Sample> void write_owner(const dds::Writer<Sample>& writer, const Owner& m) {
  Sample s{};
  set_robot_id(s, m.robot_id);
  s.host = c_str(m.host);
  s.pid = m.pid;
  s.started_ns = m.started_ns;
  writer.write(s);
}

}  // namespace

void write(const dds::Writer<saycan_msg_dds__Instruction_>& writer, const Instruction& m) {
  saycan_msg_dds__Instruction_ s{};
  s.request_id = c_str(m.request_id);
  s.robot_id = c_str(m.robot_id);
  s.text = c_str(m.text);
  s.mode = c_str(m.mode);
  s.step_limit = m.step_limit;
  writer.write(s);
}

void write(const dds::Writer<saycan_msg_dds__Cancel_>& writer, const CancelRequest& m) { write_command(writer, m); }
void write(const dds::Writer<saycan_msg_dds__Reload_>& writer, const ReloadRequest& m) { write_command(writer, m); }

void write(const dds::Writer<saycan_msg_dds__Status_>& writer, const Status& m) { write_status(writer, m); }
void write(const dds::Writer<saycan_msgs_msg_dds__Status_>& writer, const Status& m) { write_status(writer, m); }

void unregister(const dds::Writer<saycan_msg_dds__Status_>& writer, const Status& m) {
  const std::string state = state_name(m.state);
  writer.unregister(status_sample<saycan_msg_dds__Status_>(m, state));
}

void write(const dds::Writer<saycan_msg_dds__ScoreTable_>& writer, const ScoreTable& m) {
  write_score_table(writer, m);
}
void write(const dds::Writer<saycan_msgs_msg_dds__ScoreTable_>& writer, const ScoreTable& m) {
  write_score_table(writer, m);
}
void write(const dds::Writer<saycan_msg_dds__Skills_>& writer, const SkillList& m) { write_skills(writer, m); }
void write(const dds::Writer<saycan_msgs_msg_dds__Skills_>& writer, const SkillList& m) { write_skills(writer, m); }
void write(const dds::Writer<saycan_msg_dds__World_>& writer, const World& m) { write_world(writer, m); }
void write(const dds::Writer<saycan_msgs_msg_dds__World_>& writer, const World& m) { write_world(writer, m); }
void write(const dds::Writer<saycan_msg_dds__Owner_>& writer, const Owner& m) { write_owner(writer, m); }
void write(const dds::Writer<saycan_msgs_msg_dds__Owner_>& writer, const Owner& m) { write_owner(writer, m); }

Instruction from_sample(const saycan_msg_dds__Instruction_& s) {
  return {text(s.request_id), text(s.robot_id), text(s.text), text(s.mode), s.step_limit};
}

CancelRequest from_sample(const saycan_msg_dds__Cancel_& s) { return {text(s.request_id), text(s.robot_id)}; }
ReloadRequest from_sample(const saycan_msg_dds__Reload_& s) { return {text(s.request_id), text(s.robot_id)}; }

Instruction from_sample(const saycan_msgs_msg_dds__Instruction_& s, const std::string& robot_id) {
  return {text(s.request_id), robot_id, text(s.text), text(s.mode), s.step_limit};
}

CancelRequest from_sample(const saycan_msgs_msg_dds__Cancel_& s, const std::string& robot_id) {
  return {text(s.request_id), robot_id};
}

std::optional<Status> from_sample(const saycan_msg_dds__Status_& s) {
  const auto state = parse_state(text(s.state));
  if (!state) return std::nullopt;
  return Status{text(s.request_id), text(s.robot_id), *state, s.step, text(s.message), text(s.instruction)};
}

ScoreTable from_sample(const saycan_msg_dds__ScoreTable_& s) {
  ScoreTable m;
  m.request_id = text(s.request_id);
  m.robot_id = text(s.robot_id);
  // A table from another implementation may name no mode: the usual one is meant.
  try {
    m.mode = planner::parse_mode(text(s.mode));
  } catch (const std::invalid_argument&) {
  }
  m.step.index = s.step;
  for (std::uint32_t i = 0; i < s.rows._length; ++i) {
    const auto& r = s.rows._buffer[i];
    m.step.rows.push_back({text(r.skill), r.lm, r.affordance, r.combined, r.rank, r.excluded});
  }
  m.step.chosen = text(s.chosen);
  m.step.ok = s.ok;
  m.step.reason = text(s.reason);
  m.step.decision_ms = s.decision_ms;
  m.step.duration_s = s.duration_s;
  return m;
}

SkillList from_sample(const saycan_msg_dds__Skills_& s) {
  SkillList m{text(s.robot_id), {}};
  for (std::uint32_t i = 0; i < s.skills._length; ++i) {
    const auto& k = s.skills._buffer[i];
    m.skills.push_back({text(k.text), text(k.family), text(k.origin)});
  }
  return m;
}

World from_sample(const saycan_msg_dds__World_& s) {
  World m;
  m.robot_id = text(s.robot_id);
  if (const auto at = text(s.robot_at); !at.empty()) m.state.robot_at = at;
  if (const auto held = text(s.holding); !held.empty()) m.state.holding = held;
  for (std::uint32_t i = 0; i < s.drawers._length; ++i)
    m.state.drawers_open[text(s.drawers._buffer[i].drawer)] = s.drawers._buffer[i].open;
  for (std::uint32_t i = 0; i < s.objects._length; ++i)
    m.state.objects[text(s.objects._buffer[i].object)] = text(s.objects._buffer[i].place);
  m.base = {s.base_x, s.base_y, s.base_theta};
  return m;
}

Owner from_sample(const saycan_msg_dds__Owner_& s) { return {text(s.robot_id), text(s.host), s.pid, s.started_ns}; }

}  // namespace saycan::service
