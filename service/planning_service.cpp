#include "service/planning_service.hpp"

#include "planner/instruction.hpp"
#include "service/instruction_admission.hpp"
#include "service/ros2_names.hpp"
#include "service/security_documents.hpp"
#include "service/wire.hpp"

#include <chrono>
#include <stdexcept>

namespace saycan::service {
namespace {

using namespace std::chrono_literals;

constexpr std::size_t kMaxPlanners = 8;

// The robot's partition for a secured service, so that its permissions can bind it to its
// robot id; the default one otherwise.
dds::Qos robot_partition_qos(bool secured, const std::string& robot_id) {
  return secured ? dds::Qos().partitions({robot_partition(robot_id)}) : dds::Qos();
}

constexpr dds_attach_t kInstructionToken = 1, kCancelToken = 2, kStopToken = 3, kRos2InstructionToken = 4,
                       kRos2CancelToken = 5, kReloadToken = 6;

std::string steps_text(std::size_t n) { return std::to_string(n) + (n == 1 ? " step" : " steps"); }

}  // namespace

PlanningService::PlanningService(ServiceOptions options, std::shared_ptr<const SkillSet> skills, sim::Kitchen& kitchen)
    : options_(std::move(options)),
      skills_(std::move(skills)),
      kitchen_(kitchen),
      participant_(options_.domain, participant_qos(options_.security)),
      secured_(dds::is_secured(participant_)),
      topics_(participant_),
      robot_publisher_(participant_, robot_partition_qos(secured_, options_.robot_id)),
      robot_subscriber_(participant_, robot_partition_qos(secured_, options_.robot_id)),
      cancel_subscriber_(participant_, secured_ ? dds::Qos().partitions({"", kCancelAnyPartition}) : dds::Qos()),
      claim_(robot_publisher_, robot_subscriber_, topics_, options_.robot_id),
      instruction_reader_(participant_, topics_.instruction, command_qos()),
      cancel_reader_(cancel_subscriber_, topics_.cancel, command_qos()),
      status_writer_(robot_publisher_, topics_.status, state_qos(kStatusDepth)),
      score_table_writer_(robot_publisher_, topics_.score_table, state_qos(kScoreTableDepth)),
      skills_writer_(robot_publisher_, topics_.skills, state_qos(1)),
      world_writer_(robot_publisher_, topics_.world, state_qos(1)),
      instruction_ready_(instruction_reader_),
      cancel_ready_(cancel_reader_),
      stop_(participant_),
      waitset_(participant_),
      queue_(options_.queue_limit) {
  waitset_.attach(instruction_ready_, kInstructionToken);
  waitset_.attach(cancel_ready_, kCancelToken);
  waitset_.attach(stop_, kStopToken);
  try {
    reload_topic_.emplace(reload_topic(participant_));
    reload_reader_.emplace(participant_, *reload_topic_, command_qos());
    reload_ready_.emplace(*reload_reader_);
    waitset_.attach(*reload_ready_, kReloadToken);
  } catch (const dds::DdsError& e) {
    reload_reader_.reset();
    if (options_.on_note)
      options_.on_note(std::string("reload requests over DDS are not served (") + e.what() +
                       "); permissions issued before rt/saycan/reload existed do not name it");
  }
  if (is_ros2_name_token(options_.robot_id)) {
    ros2_.emplace(participant_, cancel_subscriber_, options_.robot_id);
    ros2_->attach(waitset_, kRos2InstructionToken, kRos2CancelToken);
    ros2_->publish(claim_.owner());
  } else if (options_.on_note) {
    options_.on_note("robot id '" + options_.robot_id + "' is not a ROS 2 name token (" + kRos2NameTokenRule +
                     "), so it has no ROS 2 topics " + ros2_topic(options_.robot_id, "...") +
                     "; it is served on rt/saycan/... only");
  }

  if (options_.log_dir) {
    log_.emplace(*options_.log_dir, options_.robot_id, options_.log_max_bytes);
    auto past = log_->take_past();
    for (const auto& line : past.skipped) {
      if (options_.on_note) options_.on_note("skipped " + line);
    }
    if (!past.moved_aside.empty() && options_.on_note) options_.on_note(past.moved_aside);
    if (past.requests.forgotten() > 0 && options_.on_note) {
      options_.on_note("the log holds more request ids than the last " + std::to_string(past.requests.limit()) +
                       " that are remembered; an older one sent again runs as a new request");
    }
    {
      std::lock_guard lock(status_mutex_);
      seen_ = std::move(past.requests);
    }
    for (auto s : past.finished) {
      s.robot_id = options_.robot_id;
      publish(s, false);
    }
    // Nobody is running these any more: a client waiting for them hears it.
    for (auto s : past.unfinished) {
      s.robot_id = options_.robot_id;
      s.message =
          s.state == RequestState::running ? "service restarted during execution" : "service restarted before it ran";
      s.state = RequestState::failed;
      publish(s);
    }
  }

  publish_skills();
  publish_world();

  receiver_ = std::thread([this] { receive(); });
  worker_ = std::thread([this] { work(); });
  reloader_ = std::thread([this] { reload_requested(); });
}

PlanningService::~PlanningService() { stop(); }

std::optional<std::filesystem::path> PlanningService::log_path() const {
  if (!log_) return std::nullopt;
  return log_->path();
}

void PlanningService::stop() {
  if (stopped_.exchange(true)) return;
  stop_.trigger();
  receiver_.join();
  {
    std::lock_guard lock(reload_requests_mutex_);
    reloads_closed_ = true;
  }
  reload_wanted_.notify_all();
  reloader_.join();
  for (const auto& r : queue_.close())
    publish({r.id, options_.robot_id, RequestState::canceled, 0, "the service stopped before it ran", r.text});
  worker_.join();
  status_writer_.wait_for_acks(1s);
  if (ros2_) ros2_->wait_for_acks(1s);
}

void PlanningService::receive() {
  for (;;) {
    for (const auto token : waitset_.wait(std::chrono::hours(1))) {
      if (token == kStopToken) return;
    }
    // Each sample on its own: one that cannot be handled is reported, the rest still are.
    const auto answered = [&](const char* what, auto&& answer) {
      try {
        answer();
      } catch (const std::exception& e) {
        if (options_.on_note) options_.on_note(std::string("cannot answer ") + what + ": " + e.what());
      }
    };
    instruction_reader_.take_with_info([&](const saycan_msg_dds__Instruction_& s, const dds_sample_info_t& info) {
      answered("an instruction",
               [&] { on_instruction(from_sample(s), sender_of(instruction_reader_.handle(), info)); });
    });
    cancel_reader_.take_with_info([&](const saycan_msg_dds__Cancel_& s, const dds_sample_info_t& info) {
      answered("a cancel", [&] { on_cancel(from_sample(s), sender_of(cancel_reader_.handle(), info)); });
    });
    if (reload_reader_) {
      reload_reader_->take(
          [&](const saycan_msg_dds__Reload_& s) { answered("a reload", [&] { on_reload_request(from_sample(s)); }); });
    }
    if (ros2_) {
      ros2_->take(
          [&](const Instruction& in, dds_entity_t reader, const dds_sample_info_t& info) {
            answered("an instruction", [&] { on_instruction(in, sender_of(reader, info)); });
          },
          [&](const CancelRequest& cancel, dds_entity_t reader, const dds_sample_info_t& info) {
            answered("a cancel", [&] { on_cancel(cancel, sender_of(reader, info)); });
          });
    }
  }
}

std::optional<dds::Publication> PlanningService::sender_of(dds_entity_t reader, const dds_sample_info_t& info) const {
  if (!secured_) return std::nullopt;
  return dds::matched_publication(reader, info.publication_handle);
}

void PlanningService::on_instruction(const Instruction& in, const std::optional<dds::Publication>& sender) {
  if (in.robot_id != options_.robot_id) return;  // another robot's service answers it
  const auto log_request = [&] {
    if (log_) log_->request(in);
  };
  if (!first_sight(in.request_id, "an instruction", sender, log_request)) return;

  Status status{in.request_id, options_.robot_id, RequestState::rejected, 0, "", echoed_text(in.text)};
  log_request();
  Request request;
  try {
    request = admitted_request(in, options_.planner.mode, options_.planner.step_limit);
    if (queue_.full()) {
      throw std::invalid_argument("the queue is full: " + std::to_string(queue_.limit()) + " requests are waiting");
    }
  } catch (const std::invalid_argument& e) {
    status.message = e.what();
    publish(status);
    return;
  }
  status.state = RequestState::accepted;
  status.instruction = request.text;
  publish(status);
  // Only this thread adds requests, so there is still room.
  queue_.push(std::move(request));
}

bool PlanningService::first_sight(const std::string& request_id, const char* what,
                                  const std::optional<dds::Publication>& sender,
                                  const std::function<void()>& log_request) {
  if (request_id.empty()) {
    if (options_.on_note) options_.on_note(std::string("ignored ") + what + " without a request id");
    return false;
  }
  if (const auto problem = request_id_problem(request_id); !problem.empty()) {
    log_request();
    publish_once({request_id, options_.robot_id, RequestState::rejected, 0, problem, ""});
    return false;
  }
  std::unique_lock lock(status_mutex_);
  if (seen_.find(request_id)) {
    // A resend: it runs once, and its status is there for the client, or said to be gone.
    const auto answer = answer_to_resend(request_id);
    lock.unlock();
    if (answer) publish(*answer, false);
    return false;
  }
  remember(request_id, RequestState::accepted, 0, sender ? std::optional(sender->identity) : std::nullopt);
  return true;
}

void PlanningService::on_cancel(const CancelRequest& cancel, const std::optional<dds::Publication>& sender) {
  if (cancel.robot_id != options_.robot_id) return;
  if (secured_) {
    std::lock_guard lock(status_mutex_);
    const auto* seen = seen_.find(cancel.request_id);
    if (!seen || is_final(seen->state)) return;  // nothing to cancel
    if (const auto refusal = cancel_refusal(cancel.request_id, sender); !refusal.empty()) {
      // Under the same lock as the final status, so that the answer never follows it and
      // takes its place on the topic.
      publish_locked({cancel.request_id, options_.robot_id, seen->state, seen->step, refusal, ""}, true);
      return;
    }
  }
  // A running request answers for itself when its planner stops; an unknown or finished one
  // has nothing to cancel.
  if (queue_.cancel(cancel.request_id) == RequestQueue::Canceled::waiting) {
    publish({cancel.request_id, options_.robot_id, RequestState::canceled, 0, "canceled before it ran", ""});
  }
}

std::string PlanningService::cancel_refusal(const std::string& request_id,
                                            const std::optional<dds::Publication>& sender) const {
  if (!sender) return std::string(kCancelRefused) + "its sender left before its identity could be checked";
  for (const auto& p : sender->partitions) {
    if (p == kCancelAnyPartition) return "";  // access control let only a cancel-any operator write there
  }
  const auto& requester = seen_.find(request_id)->sender;
  if (requester && *requester == sender->identity) return "";
  return std::string(kCancelRefused) +
         "it came from another identity than the one that sent the request, and only that one or an operator holding "
         "cancel-any may cancel it";
}

void PlanningService::remember(const std::string& request_id, RequestState state, int step,
                               std::optional<std::array<std::uint8_t, 6>> sender) {
  seen_.remember(request_id, {state, step, sender});
}

std::optional<Status> PlanningService::answer_to_resend(const std::string& request_id) const {
  const auto& seen = *seen_.find(request_id);
  if (!is_final(seen.state)) return std::nullopt;  // waiting or running: its status is out there
  for (const auto& s : retained_) {
    if (s.request_id == request_id) return std::nullopt;  // still handed to every reader
  }
  return Status{request_id,
                options_.robot_id,
                seen.state,
                seen.step,
                "this request ended earlier (" + state_name(seen.state) + " after " +
                    steps_text(static_cast<std::size_t>(seen.step)) +
                    "); its final status had expired, so only its state and step count are known now",
                ""};
}

void PlanningService::work() {
  while (const auto request = queue_.pop()) {
    {
      std::lock_guard lock(skills_mutex_);
      executing_ = true;
    }
    try {
      execute(*request);
    } catch (const std::exception& e) {
      if (options_.on_note) options_.on_note("cannot publish the end of request " + request->id + ": " + e.what());
    }
    {
      std::lock_guard lock(skills_mutex_);
      executing_ = false;
      adopt_pending_skills();
    }
    queue_.finish();
  }
}

void PlanningService::on_reload_request(const ReloadRequest& request) {
  if (request.robot_id != options_.robot_id) return;
  // Not logged: the run log is of instructions, which a restarted service answers for.
  if (!first_sight(request.request_id, "a reload", std::nullopt, [] {})) return;
  publish({request.request_id, options_.robot_id, RequestState::accepted, 0, "reloading the skills", ""}, false);
  {
    std::lock_guard lock(reload_requests_mutex_);
    reload_requests_.push_back(request.request_id);
  }
  reload_wanted_.notify_one();
}

void PlanningService::reload_requested() {
  std::unique_lock lock(reload_requests_mutex_);
  for (;;) {
    reload_wanted_.wait(lock, [&] { return reloads_closed_ || !reload_requests_.empty(); });
    if (reloads_closed_) break;
    const auto id = reload_requests_.front();
    reload_requests_.pop_front();
    lock.unlock();
    try {
      const auto outcome = reload();
      publish({id, options_.robot_id, outcome.reloaded ? RequestState::succeeded : RequestState::failed, 0,
               outcome.message, ""},
              false);
    } catch (const std::exception& e) {
      if (options_.on_note) options_.on_note("cannot answer reload " + id + ": " + e.what());
    }
    lock.lock();
  }
  for (const auto& id : reload_requests_)
    publish({id, options_.robot_id, RequestState::canceled, 0, "the service stopped before it reloaded", ""}, false);
}

ReloadOutcome PlanningService::reload() {
  std::lock_guard lock(reload_mutex_);
  ReloadOutcome outcome;
  try {
    if (!options_.load_skills) throw std::runtime_error("this service cannot read its skills again");
    auto skills = options_.load_skills();
    outcome.skills = skills->registry.size();
    replace_skills(std::move(skills));
    outcome.reloaded = true;
    outcome.message = "reloaded, " + std::to_string(outcome.skills) + " skills from the next request on";
  } catch (const std::exception& e) {
    outcome.message = std::string("reload failed, the skills in use stay: ") + e.what();
  }
  if (options_.on_reload) options_.on_reload(outcome);
  return outcome;
}

void PlanningService::replace_skills(std::shared_ptr<const SkillSet> skills) {
  std::lock_guard lock(skills_mutex_);
  pending_skills_ = std::move(skills);
  if (!executing_) adopt_pending_skills();
}

void PlanningService::adopt_pending_skills() {
  if (!pending_skills_) return;
  // The planners hold the old set's registry, value function and models.
  planners_.clear();
  skills_ = std::move(pending_skills_);
  publish_skills();
}

void PlanningService::publish_skills() {
  SkillList list{options_.robot_id, {}};
  for (const auto& e : skills_->registry.entries())
    list.skills.push_back({e.skill->text(), e.skill->family(), e.origin});
  write(skills_writer_, list);
  if (ros2_) ros2_->publish(list);
}

planner::Planner& PlanningService::planner_for(const Request& request) {
  const auto key = std::make_pair(request.mode, request.step_limit);
  if (auto it = planners_.find(key); it != planners_.end()) return it->second;
  if (planners_.size() >= kMaxPlanners) planners_.clear();
  auto options = options_.planner;
  options.mode = request.mode;
  options.step_limit = request.step_limit;
  return planners_.try_emplace(key, skills_->models, skills_->affordance, skills_->registry, options).first->second;
}

void PlanningService::execute(const Request& request) {
  Status status{request.id, options_.robot_id, RequestState::running, 0, "", request.text};
  publish(status);
  const auto on_step = [&](const planner::StepRecord& step) {
    if (log_) log_->step(request.id, step);
    const ScoreTable table{request.id, options_.robot_id, request.mode, step};
    write(score_table_writer_, table);
    if (ros2_) ros2_->publish(table);
    publish_world();
    status.step = step.index;
    status.message = step.chosen + (step.ok ? ": ok" : ": failed: " + step.reason);
    publish(status);
    if (options_.step_pause.count() > 0) queue_.sleep_unless_canceled(options_.step_pause);
  };
  try {
    const auto result = planner_for(request).run(request.text, kitchen_, on_step, &queue_.cancel_flag());
    status.step = static_cast<int>(result.steps.size());
    switch (result.end) {
      case planner::RunEnd::done: status.state = RequestState::succeeded; break;
      case planner::RunEnd::canceled: status.state = RequestState::canceled; break;
      case planner::RunEnd::refused: status.state = RequestState::rejected; break;
      case planner::RunEnd::step_limit:
      case planner::RunEnd::infeasible: status.state = RequestState::failed; break;
    }
    status.message = result.message;
    if (!result.corrections.empty())
      status.message += "; " + planner::read_as_text(result.instruction, result.corrections);
    if (result.end == planner::RunEnd::canceled && stopped_)
      status.message = "the service stopped after " + steps_text(result.steps.size());
  } catch (const planner::InstructionError& e) {
    status.state = RequestState::rejected;
    status.message = e.what();
  } catch (const std::exception& e) {
    status.state = RequestState::failed;
    status.message = std::string("planning failed: ") + e.what();
  }
  publish(status);
}

void PlanningService::publish(const Status& status, bool logged) {
  std::lock_guard lock(status_mutex_);
  publish_locked(status, logged);
}

void PlanningService::publish_locked(const Status& status, bool logged) {
  // Logged before it is published: what a client heard of, a restarted service knows of.
  if (logged && log_) log_->status(status);
  write(status_writer_, status);
  if (ros2_) ros2_->publish(status);
  if (auto* seen = seen_.find(status.request_id)) {
    seen->state = status.state;
    seen->step = status.step;
  }
  if (!is_final(status.state)) return;
  if (logged && options_.on_final) options_.on_final(status);
  retained_.push_back(status);
  if (retained_.size() > kRetainedStatuses) {
    unregister(status_writer_, retained_.front());
    retained_.pop_front();
  }
}

void PlanningService::publish_once(const Status& status) {
  std::lock_guard lock(status_mutex_);
  if (log_) log_->status(status);
  write(status_writer_, status);
  unregister(status_writer_, status);
  // A keyless topic has one instance, nothing to unregister; it keeps the last few anyway.
  if (ros2_) ros2_->publish(status);
  if (options_.on_final) options_.on_final(status);
}

void PlanningService::publish_world() {
  const World world{options_.robot_id, kitchen_.symbolic(), kitchen_.sim().state().base};
  write(world_writer_, world);
  if (ros2_) ros2_->publish(world);
}

}  // namespace saycan::service
