#include "dashboard/fleet_link.hpp"

#include "service/request_id.hpp"

namespace saycan::dashboard {
namespace {

using namespace std::chrono_literals;
using Clock = service::ServiceClient::Clock;

// How often the thread looks at the outgoing instructions between samples, and how long it
// resends one that no service answered yet: as `saycan send`, since a sample written before
// the reader matched is lost, and the service runs a request id once however often it comes.
constexpr auto kWake = 50ms;
constexpr auto kResendFor = 10s;

}  // namespace

FleetLink::FleetLink(dds_domainid_t domain, const std::optional<service::SecurityIdentity>& security,
                     const sim::Scene& scene, EventStream& events)
    : fleet_(scene), events_(events), client_(domain, security), thread_([this] { run(); }) {}

FleetLink::~FleetLink() {
  stop_ = true;
  thread_.join();
}

void FleetLink::apply(const Events& events) {
  for (const auto& e : events) events_.publish(sse_event(e.name, e.data));
}

void FleetLink::run() {
  // Each handler holds the lock while it publishes, so that a new subscriber's snapshot and
  // the events after it come in order.
  const auto locked = [this](auto on) {
    return [this, on](const auto& message) {
      std::lock_guard lock(mutex_);
      apply((fleet_.*on)(message));
    };
  };
  service::ServiceClient::Handlers handlers;
  handlers.status = locked(&Fleet::on_status);
  handlers.score_table = locked(&Fleet::on_score_table);
  handlers.skills = locked(&Fleet::on_skills);
  handlers.world = locked(&Fleet::on_world);
  handlers.service_gone = locked(&Fleet::on_gone);
  while (!stop_) {
    client_.poll(Clock::now() + kWake, handlers);
    write_outgoing();
  }
}

void FleetLink::write_outgoing() {
  std::vector<service::Instruction> instructions;
  std::vector<service::CancelRequest> cancels;
  {
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    std::erase_if(outgoing_, [&](const auto& o) { return fleet_.heard_of(o.first) || now > o.second.give_up; });
    for (const auto& [id, o] : outgoing_) instructions.push_back(o.instruction);
    cancels.swap(cancels_);
  }
  // Every wake while unanswered: a service ignores a request id it has already seen. The first
  // write succeeded (send() made it), so these fail only as DDS fails.
  for (const auto& i : instructions) {
    try {
      client_.send(i);
    } catch (const std::exception&) {
    }
  }
  for (const auto& c : cancels) {
    try {
      client_.cancel(c);
    } catch (const std::exception& e) {  // this identity may not cancel: the page says so
      std::lock_guard lock(mutex_);
      apply(fleet_.on_cancel_refused(c.request_id, e.what()));
    }
  }
}

nlohmann::json FleetLink::robots() const {
  std::lock_guard lock(mutex_);
  return fleet_.robots_json();
}

std::shared_ptr<EventStream::Subscription> FleetLink::subscribe() {
  std::lock_guard lock(mutex_);
  std::string first;
  for (const auto& e : fleet_.snapshot()) first += sse_event(e.name, e.data);
  return events_.subscribe(first);
}

std::optional<std::string> FleetLink::report(const std::string& request_id) const {
  std::lock_guard lock(mutex_);
  return fleet_.report(request_id);
}

std::optional<std::string> FleetLink::send(const std::string& robot_id, const InstructionBody& body) {
  std::lock_guard lock(mutex_);
  if (!fleet_.has_robot(robot_id)) return std::nullopt;
  const service::Instruction instruction{service::new_request_id(), robot_id, body.text, body.mode, body.step_limit};
  // Written here first, so that an identity that may not send is told at once.
  client_.send(instruction);
  outgoing_[instruction.request_id] = {instruction, Clock::now() + kResendFor};
  apply(fleet_.on_sent(instruction));
  return instruction.request_id;
}

bool FleetLink::cancel(const std::string& request_id) {
  std::lock_guard lock(mutex_);
  const auto robot = fleet_.robot_of(request_id);
  if (!robot) return false;
  cancels_.push_back({request_id, *robot});
  return true;
}

}  // namespace saycan::dashboard
