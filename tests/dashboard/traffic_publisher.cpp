// Traffic for the dashboard's figures: ROBOTS robots' services as seen on the wire (their
// skills, then request after request of five steps: RUNNING, a 53-row score table, the world
// and a status per step, SUCCEEDED, the last 100 final statuses kept on the topic as a service
// keeps them), one step every STEP_MS per robot, for SECONDS. Prints
// "table REQUEST STEP EPOCH_MS" as each table is written, for timing its way to the page.
//
// usage: dashboard_traffic DOMAIN ROBOTS SECONDS STEP_MS SCENE
#include "service/dds/participant.hpp"
#include "service/dds/writer.hpp"
#include "service/request_id.hpp"
#include "service/topics.hpp"
#include "service/wire.hpp"
#include "sim/scene.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string>
#include <thread>
#include <vector>

using namespace saycan;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kSkills = 53, kSteps = 5;
constexpr std::size_t kRetainedStatuses = 100;

planner::StepRecord step_record(int index) {
  planner::StepRecord step;
  step.index = index;
  step.chosen = index == kSteps ? "done" : "skill " + std::to_string(index);
  step.ok = true;
  for (int k = 0; k < kSkills; ++k) {
    const std::string skill = k == kSkills - 1 ? "done" : "skill " + std::to_string(k + 1);
    const bool chosen = skill == step.chosen;
    step.rows.push_back(
        {skill, chosen ? 0.6 : 0.4 / kSkills, 1.0, chosen ? 0.6 : 0.4 / kSkills, chosen ? 1 : k + 2, false, 0});
  }
  return step;
}

double epoch_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: dashboard_traffic DOMAIN ROBOTS SECONDS STEP_MS SCENE\n");
    return 2;
  }
  const auto domain = static_cast<dds_domainid_t>(std::atoi(argv[1]));
  const int robots = std::atoi(argv[2]);
  const auto until = Clock::now() + std::chrono::seconds(std::atoi(argv[3]));
  const auto step_pause = std::chrono::milliseconds(std::atoi(argv[4]));
  const auto scene = sim::Scene::load(argv[5]);

  service::dds::Participant participant(domain);
  service::Topics topics(participant);
  service::dds::Writer<saycan_msg_dds__Status_> status(participant, topics.status,
                                                       service::state_qos(service::kStatusDepth));
  service::dds::Writer<saycan_msg_dds__ScoreTable_> tables(participant, topics.score_table,
                                                           service::state_qos(service::kScoreTableDepth));
  service::dds::Writer<saycan_msg_dds__Skills_> skills(participant, topics.skills, service::state_qos(1));
  service::dds::Writer<saycan_msg_dds__World_> world(participant, topics.world, service::state_qos(1));

  std::vector<std::string> ids;
  for (int r = 0; r < robots; ++r) ids.push_back("traffic-" + std::to_string(r));
  sim::SymbolicState state;
  for (const auto& o : scene.objects()) state.objects[o.name] = o.place;
  const auto& locations = scene.locations();
  for (const auto& id : ids) {
    service::SkillList list{id, {}};
    for (int k = 0; k < kSkills; ++k) list.skills.push_back({"skill " + std::to_string(k + 1), "find", "built-in"});
    service::write(skills, list);
    service::write(world, service::World{id, state, locations.front().nav});
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the dashboard matches the writers

  std::vector<std::string> requests(ids.size());
  std::deque<service::Status> retained;
  int step = 0;
  while (Clock::now() < until) {
    step = step % kSteps + 1;
    for (std::size_t r = 0; r < ids.size(); ++r) {
      if (step == 1) {
        requests[r] = service::new_request_id();
        service::write(status,
                       service::Status{requests[r], ids[r], service::RequestState::running, 0, "", "bring me a snack"});
      }
      std::printf("table %s %d %.3f\n", requests[r].c_str(), step, epoch_ms());
      std::fflush(stdout);
      service::write(tables, service::ScoreTable{requests[r], ids[r], planner::Mode::saycan, step_record(step)});
      service::write(world,
                     service::World{ids[r], state, locations[static_cast<std::size_t>(step) % locations.size()].nav});
      const bool last = step == kSteps;
      const service::Status s{requests[r],
                              ids[r],
                              last ? service::RequestState::succeeded : service::RequestState::running,
                              step,
                              last ? "done after 5 steps" : "ok",
                              "bring me a snack"};
      service::write(status, s);
      if (last) {
        // As a service does: the last 100 final statuses stay on the topic, older ones go.
        retained.push_back(s);
        if (retained.size() > kRetainedStatuses) {
          service::unregister(status, retained.front());
          retained.pop_front();
        }
      }
    }
    std::this_thread::sleep_for(step_pause);
  }
  return 0;
}
