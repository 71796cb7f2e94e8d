// The core of `saycan serve`: one robot's planning service on a DDS domain.
//
// A thread receives: an instruction for this robot is checked (request id, text, mode, step
// limit) and answered at once, ACCEPTED into the queue or REJECTED with the reason; a request
// id seen before is ignored, so a client may resend until it hears an answer and the request
// still runs once. A cancel removes a waiting request at once and stops the running one
// between steps. Another thread executes the requests one at a time with the planner, on one
// kitchen that stays as each run leaves it, publishing every step's score table, the world and
// the status. Every request ends in exactly one final status: SUCCEEDED, FAILED, REJECTED or
// CANCELED.
//
// Nothing a client sends stops the service: a bad sample is answered or, without a request
// id to answer, reported through on_note. A request id that cannot be used (too long, not
// printable ASCII) is answered REJECTED once, to whoever listens then, and neither remembered
// nor kept for late joiners, so that such ids cannot fill the service's memory. A resent
// request id whose final status has expired (only the last 100 are kept on the topic) is
// answered with its final state again and a message that says so, never with silence; the
// last 100,000 request ids are remembered (RememberedRequests), an older one is taken as new.
//
// It starts only when no other live service answers for its robot id on the domain
// (RobotClaim), and with a log only when no other service writes to that directory.
//
// It serves its robot on the ROS 2 topics rt/<robot id>/saycan/... too (Ros2Mirror), when the
// robot id is a ROS 2 name token; otherwise it says so through on_note and serves the keyed
// topics only.
//
// With a DDS Security identity (ServiceOptions::security, or CYCLONEDDS_URI's) it publishes in its robot's partition,
// which its permissions name (service/security_documents.hpp), and binds each request to the
// identity that sent it: a cancel is honoured only from that identity, or written in the
// cancel-any partition that only an operator holding cancel-any may write in; any other is
// answered with the request's status and a message saying why it was refused. Without one,
// anybody on the domain may cancel anything, as there is nobody to tell apart.
//
// It reads its skills again (ServiceOptions::load_skills) when asked, by saycan serve on SIGHUP
// or by a client on rt/saycan/reload, both through reload(): it reads them while it keeps
// serving, and changes over between two requests, so that a run plans with one set from its
// first step to its last, without touching the queue. A reload request is answered on the
// status topic like an instruction (ACCEPTED, then SUCCEEDED with the new skill count or FAILED
// with why the skills in use stay). Secured, only an operator's permissions allow writing
// rt/saycan/reload (service/security_documents.hpp): DDS matches nobody else's writer.
#pragma once

#include "affordance/affordance_scorer.hpp"
#include "lm/language_model.hpp"
#include "planner/planner.hpp"
#include "service/dds/guard_condition.hpp"
#include "service/dds/participant.hpp"
#include "service/dds/publication.hpp"
#include "service/dds/publisher.hpp"
#include "service/dds/read_condition.hpp"
#include "service/dds/reader.hpp"
#include "service/dds/security_state.hpp"
#include "service/dds/subscriber.hpp"
#include "service/dds/waitset.hpp"
#include "service/dds/writer.hpp"
#include "service/messages.hpp"
#include "service/remembered_requests.hpp"
#include "service/request_queue.hpp"
#include "service/robot_claim.hpp"
#include "service/ros2_mirror.hpp"
#include "service/run_log.hpp"
#include "service/security_identity.hpp"
#include "service/topics.hpp"
#include "sim/kitchen.hpp"
#include "skills/skill_registry.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>

namespace saycan::service {

inline constexpr std::size_t kDefaultQueueLimit = 16;

// The skills a service plans with, the value function built over that registry (same skills,
// same order) and the language models with the words learned for those skills
// (planner/learned_words.hpp): they are replaced together.
struct SkillSet {
  skills::SkillRegistry registry;
  affordance::AffordanceScorer affordance;
  std::vector<lm::LanguageModel> models;
};

struct ReloadOutcome {
  bool reloaded = false;   // false: the skills in use stay
  std::size_t skills = 0;  // the new set's, when reloaded
  std::string message;     // "reloaded, 55 skills from the next request on", or why not
};

struct ServiceOptions {
  std::string robot_id = "robot";
  dds_domainid_t domain = DDS_DOMAIN_DEFAULT;
  std::optional<SecurityIdentity> security;
  std::size_t queue_limit = kDefaultQueueLimit;
  // For requests that name no mode (mode "") or no step limit (0).
  planner::PlannerOptions planner;
  // A wait after each step before the next, to watch a run step by step (a cancel cuts it
  // short); none by default.
  std::chrono::milliseconds step_pause{0};
  std::optional<std::filesystem::path> log_dir;
  std::uintmax_t log_max_bytes = kDefaultLogMaxBytes;  // rotated past this
  // Every final status, and one line for what could not be answered.
  std::function<void(const Status&)> on_final;
  std::function<void(const std::string&)> on_note;
  // Reads the skills again, throwing to say why the set in use must stay; without it every
  // reload fails so.
  std::function<std::shared_ptr<const SkillSet>()> load_skills;
  // The outcome of every reload, whoever asked for it.
  std::function<void(const ReloadOutcome&)> on_reload;
};

class PlanningService {
 public:
  // Joins the domain, answers for what a previous run left unfinished in the log (FAILED,
  // "service restarted during execution"), publishes the skills, the world and the past
  // statuses, and starts serving.
  PlanningService(ServiceOptions options, std::shared_ptr<const SkillSet> skills, sim::Kitchen& kitchen);
  ~PlanningService();
  PlanningService(const PlanningService&) = delete;
  PlanningService& operator=(const PlanningService&) = delete;

  // Stops serving: the running request ends CANCELED after its current step, the waiting ones
  // CANCELED at once; returns when their statuses have been acknowledged (or a second passed).
  void stop();

  // Reads the skills with ServiceOptions::load_skills and plans with them from the next
  // request on (replace_skills); reports the outcome to on_reload too. One at a time.
  ReloadOutcome reload();

  const ServiceOptions& options() const { return options_; }
  // Where the run log is, when there is one.
  std::optional<std::filesystem::path> log_path() const;

 private:
  void receive();
  void work();
  // `sender`: who wrote it, when secured and still known.
  void on_instruction(const Instruction& instruction, const std::optional<dds::Publication>& sender);
  void on_cancel(const CancelRequest& cancel, const std::optional<dds::Publication>& sender);
  // Whether to act on a request (an instruction, a reload): its id is new, usable, and now
  // remembered with its sender. An id that cannot be used is answered REJECTED, after
  // `log_request`; a resent one as answer_to_resend says; `what` names it when it has none.
  bool first_sight(const std::string& request_id, const char* what, const std::optional<dds::Publication>& sender,
                   const std::function<void()>& log_request);
  // Why the cancel's sender may not cancel the request, or "" (with status_mutex_ held).
  std::string cancel_refusal(const std::string& request_id, const std::optional<dds::Publication>& sender) const;
  std::optional<dds::Publication> sender_of(dds_entity_t reader, const dds_sample_info_t& info) const;
  void execute(const Request& request);
  // Remembers a request id with where it stands (with status_mutex_ held).
  void remember(const std::string& request_id, RequestState state, int step,
                std::optional<std::array<std::uint8_t, 6>> sender = std::nullopt);
  // What to answer to a request id seen before, if anything (with status_mutex_ held).
  std::optional<Status> answer_to_resend(const std::string& request_id) const;
  planner::Planner& planner_for(const Request& request);
  void publish(const Status& status, bool logged = true);
  void publish_locked(const Status& status, bool logged);  // with status_mutex_ held
  // Logged, written and at once forgotten: for a request id that cannot be used.
  void publish_once(const Status& status);
  void publish_world();
  void publish_skills();
  void adopt_pending_skills();  // with skills_mutex_ held
  // Plans with `skills` from the next request on: at once when none is running, else as soon
  // as the running one ends; the waiting requests stay queued. Publishes the new skills.
  void replace_skills(std::shared_ptr<const SkillSet> skills);
  void on_reload_request(const ReloadRequest& request);
  // Runs the reloads asked for over DDS, off the receiving thread, which keeps answering while
  // the skills are read.
  void reload_requested();

  ServiceOptions options_;
  // The set the worker plans with; a replacement waits in pending_skills_ while a request
  // runs (executing_), all three guarded by skills_mutex_.
  std::shared_ptr<const SkillSet> skills_, pending_skills_;
  bool executing_ = false;
  std::mutex skills_mutex_;
  sim::Kitchen& kitchen_;
  std::optional<RunLog> log_;

  dds::Participant participant_;
  bool secured_;
  Topics topics_;
  // The robot's partition when secured, the default one otherwise; cancels in the default one
  // and the cancel-any one.
  dds::Publisher robot_publisher_;
  dds::Subscriber robot_subscriber_, cancel_subscriber_;
  RobotClaim claim_;
  std::optional<Ros2Mirror> ros2_;  // when the robot id is a ROS 2 name token
  dds::Reader<saycan_msg_dds__Instruction_> instruction_reader_;
  dds::Reader<saycan_msg_dds__Cancel_> cancel_reader_;
  dds::Writer<saycan_msg_dds__Status_> status_writer_;
  dds::Writer<saycan_msg_dds__ScoreTable_> score_table_writer_;
  dds::Writer<saycan_msg_dds__Skills_> skills_writer_;
  dds::Writer<saycan_msg_dds__World_> world_writer_;
  dds::ReadCondition instruction_ready_, cancel_ready_;
  // None when this identity's permissions do not name rt/saycan/reload.
  std::optional<dds::Topic<saycan_msg_dds__Reload_>> reload_topic_;
  std::optional<dds::Reader<saycan_msg_dds__Reload_>> reload_reader_;
  std::optional<dds::ReadCondition> reload_ready_;
  dds::GuardCondition stop_;
  dds::WaitSet waitset_;

  RequestQueue queue_;
  // Request ids answered (the log's included), the most recent ones, with the state each
  // last reached; guarded by status_mutex_.
  RememberedRequests seen_;
  // One planner per mode and step limit asked for, kept so that its language model session
  // keeps the prompt's common beginning evaluated from one request to the next.
  std::map<std::pair<planner::Mode, int>, planner::Planner> planners_;
  std::mutex status_mutex_;
  std::deque<Status> retained_;  // final statuses still handed to late joiners
  std::atomic<bool> stopped_{false};
  std::mutex reload_mutex_;  // one reload at a time, whoever asked
  // The request ids of the reloads asked for over DDS and not yet run, guarded by
  // reload_requests_mutex_; reloads_closed_ once the service stops.
  std::deque<std::string> reload_requests_;
  bool reloads_closed_ = false;
  std::mutex reload_requests_mutex_;
  std::condition_variable reload_wanted_;
  std::thread receiver_, worker_, reloader_;
};

}  // namespace saycan::service
