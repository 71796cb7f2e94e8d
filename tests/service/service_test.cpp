// The planning service over real DDS on loopback: `saycan serve` processes, each test on a DDS
// domain of its own, and clients in this process.
#include "service_fixture.hpp"

#include "support/program_run.hpp"
#include "support/temp_dir.hpp"

#include <nlohmann/json.hpp>

#include <csignal>
#include <fstream>
#include <set>

namespace saycan::service::test {
namespace {

std::vector<RequestState> states_of(const std::vector<Status>& statuses) {
  std::vector<RequestState> out;
  for (const auto& s : statuses) out.push_back(s.state);
  return out;
}

TEST(Service, AnInstructionRunsToOneFinalStatusWithAScoreTablePerStep) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("round-trip");
  auto service = serve(70, robot);
  Recorder r(70);
  ASSERT_TRUE(r.find(robot));
  const auto id = r.send(robot, "bring me a snack");
  const auto final = r.wait_final(id);
  r.listen(300ms);  // anything after the final status would be a mistake

  const auto states = states_of(r.statuses(id));
  ASSERT_GE(states.size(), 3u);
  EXPECT_EQ(states[0], RequestState::accepted);
  EXPECT_EQ(states[1], RequestState::running);
  EXPECT_EQ(r.finals(id), 1);
  EXPECT_TRUE(is_final(states.back()));
  EXPECT_TRUE(final.state == RequestState::succeeded || final.state == RequestState::failed) << final.message;
  EXPECT_EQ(final.instruction, "bring me a snack");

  const auto tables = r.tables(id);
  ASSERT_EQ(static_cast<int>(tables.size()), final.step);
  const std::size_t skills = r.skills().at(robot).skills.size();
  EXPECT_EQ(skills, 53u);
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const auto& t = tables[k];
    EXPECT_EQ(t.step.index, static_cast<int>(k) + 1);
    EXPECT_EQ(t.robot_id, robot);
    ASSERT_EQ(t.step.rows.size(), skills);
    int chosen_rank = 0;
    for (const auto& row : t.step.rows) {
      if (row.skill == t.step.chosen) chosen_rank = row.rank;
      EXPECT_GE(row.lm, 0.0);
      EXPECT_LE(row.lm, 1.0);
    }
    EXPECT_EQ(chosen_rank, 1) << "step " << t.step.index << " chose " << t.step.chosen;
  }
  // The world as the run left it.
  ASSERT_TRUE(r.worlds().count(robot));
  EXPECT_EQ(r.worlds().at(robot).state.objects.size(), 15u);
  if (!std::getenv("SAYCAN_TEST_MODEL")) {
    // The shipped model brings a snack.
    EXPECT_EQ(final.state, RequestState::succeeded) << final.message;
    EXPECT_EQ(tables.back().step.chosen, "done");
  }
}

// A client learns from the final status how the service read a mistyped request.
TEST(Service, TheFinalStatusSaysHowAMistypedRequestWasRead) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("mistyped");
  auto service = serve(89, robot);
  Recorder r(89);
  ASSERT_TRUE(r.find(robot));
  const auto id = r.send(robot, "bring me the jalepeno chps");
  const auto final = r.wait_final(id);
  EXPECT_EQ(final.instruction, "bring me the jalepeno chps");
  EXPECT_NE(final.message.find("read as \"bring me the jalapeno chips\" (jalepeno -> jalapeno, chps -> chips)"),
            std::string::npos)
      << final.message;
}

TEST(Service, CancelStopsARunningRequestBetweenStepsAndAWaitingOneAtOnce) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("cancel");
  auto service = serve(71, robot, {"--step-pause", "0.5"});
  Recorder r(71);
  ASSERT_TRUE(r.find(robot));
  const auto running = r.send(robot, "bring me a snack", 12, "affordance-only");
  ASSERT_TRUE(r.until([&] { return !r.tables(running).empty(); }));
  const auto waiting = r.send(robot, "bring me a fruit", 12, "affordance-only");
  ASSERT_TRUE(r.until([&] { return r.has_state(waiting, RequestState::accepted); }));

  r.cancel(waiting, robot);
  const auto w = r.wait_final(waiting, 5s);
  EXPECT_EQ(w.state, RequestState::canceled);
  EXPECT_EQ(w.step, 0);
  EXPECT_EQ(states_of(r.statuses(waiting)),
            (std::vector<RequestState>{RequestState::accepted, RequestState::canceled}));

  const auto began = Clock::now();
  r.cancel(running, robot);
  const auto f = r.wait_final(running, 5s);
  EXPECT_EQ(f.state, RequestState::canceled) << f.message;
  EXPECT_LT(Clock::now() - began, 1500ms) << "the pause after a step is cut short";
  EXPECT_GE(f.step, 1);
  EXPECT_LT(f.step, 12);
  EXPECT_EQ(static_cast<int>(r.tables(running).size()), f.step);
  r.listen(300ms);
  EXPECT_EQ(r.finals(running), 1);
  EXPECT_EQ(r.finals(waiting), 1);
}

// The skills the service last published for `robot`, by text.
std::set<std::string> published_skills(const Recorder& r, const std::string& robot) {
  std::set<std::string> texts;
  if (r.skills().count(robot)) {
    for (const auto& s : r.skills().at(robot).skills) texts.insert(s.text);
  }
  return texts;
}

// How a service's skills are reloaded in a test, by signal or by `saycan reload`: each checks
// how the service answered, the first when it reloaded, the second when it kept its skills.
struct Reloads {
  std::function<void(const ServeProcess&)> taken, refused;
};

// A plugin added while a request runs and another waits: the running one ends with the old
// skills, the waiting one stays queued and runs with the new. Then a plugin that cannot be
// loaded: the reload is refused whole, and the skills in use stay.
void reloads_between_requests(dds_domainid_t domain, const std::string& robot, const Reloads& reload) {
  saycan::test::TempDir plugins;
  std::filesystem::copy_file(std::filesystem::path(SAYCAN_PLUGIN_DIR) / "throw_away.json", plugins / "throw_away.json");
  auto service = serve(domain, robot, {"--plugins", plugins.path().string(), "--step-pause", "2"});
  Recorder r(domain);
  ASSERT_TRUE(r.find(robot));
  ASSERT_TRUE(r.until([&] { return published_skills(r, robot).size() == 54; }));

  const auto running = r.send(robot, "bring me a snack", 3);
  ASSERT_TRUE(r.until([&] { return !r.tables(running).empty(); }));
  const auto waiting = r.send(robot, "bring me a fruit", 2);
  ASSERT_TRUE(r.until([&] { return r.has_state(waiting, RequestState::accepted); }));
  std::filesystem::copy_file(std::filesystem::path(SAYCAN_PLUGIN_DIR) / "wipe_table.so", plugins / "wipe_table.so");
  reload.taken(service);

  r.wait_final(running);
  const auto w = r.wait_final(waiting);
  EXPECT_NE(w.state, RequestState::canceled) << w.message;
  for (const auto& t : r.tables(running)) EXPECT_EQ(t.step.rows.size(), 54u) << "a run changed its skills midway";
  ASSERT_FALSE(r.tables(waiting).empty());
  for (const auto& t : r.tables(waiting)) EXPECT_EQ(t.step.rows.size(), 55u);
  ASSERT_TRUE(r.until([&] { return published_skills(r, robot).count("wipe the table") == 1; }));

  std::filesystem::copy_file(std::filesystem::path(SAYCAN_TEST_PLUGIN_DIR) / "wrong_abi.so", plugins / "wrong_abi.so");
  reload.refused(service);
  // The line may reach the pipe in pieces (it did under the sanitizers): wait for its reason too.
  EXPECT_TRUE(service.wait_for_output("wrong_abi.so", 10s)) << service.output();
  r.listen(300ms);
  EXPECT_EQ(published_skills(r, robot).size(), 55u);
  const auto after = r.send(robot, "wipe the table", 1, "affordance-only");
  r.wait_final(after);
  ASSERT_FALSE(r.tables(after).empty());
  for (const auto& t : r.tables(after)) EXPECT_EQ(t.step.rows.size(), 55u);
}

TEST(Service, SighupReloadsThePluginsBetweenRequestsAndKeepsThemWhenOneFailsToLoad) {
  SAYCAN_REQUIRE_MODEL();
  const auto signaled = [](const std::string& printed) {
    return [printed](const ServeProcess& service) {
      service.send_signal(SIGHUP);
      EXPECT_TRUE(service.wait_for_output(printed, 30s)) << service.output();
    };
  };
  reloads_between_requests(81, robot_id("reload"),
                           {signaled("saycan serve: reloaded, 55 skills"),
                            signaled("saycan serve: reload failed, the skills in use stay: ")});
}

// saycan reload asks over DDS for what SIGHUP does, and prints the service's answer.
TEST(Service, SaycanReloadReloadsThePluginsOverDdsAndSaysWhenTheSkillsInUseStay) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("dds-reload");
  const auto reload = [&] { return saycan::test::run(saycan({"reload", "--domain", "94", "--robot-id", robot})); };
  const auto taken = [&](const ServeProcess& service) {
    const auto reloaded = reload();
    EXPECT_EQ(reloaded.exit, 0) << reloaded.out << reloaded.err;
    EXPECT_EQ(reloaded.out, "robot " + robot + ": reloaded, 55 skills from the next request on\n") << reloaded.err;
    EXPECT_TRUE(service.wait_for_output("saycan serve: reloaded, 55 skills", 10s)) << service.output();
  };
  const auto refused = [&](const ServeProcess&) {
    const auto kept = reload();
    EXPECT_EQ(kept.exit, 1) << kept.out << kept.err;
    EXPECT_NE(kept.out.find("robot " + robot + ": reload failed, the skills in use stay: "), std::string::npos)
        << kept.out;
    EXPECT_NE(kept.out.find("wrong_abi.so"), std::string::npos) << kept.out;
  };
  reloads_between_requests(94, robot, {taken, refused});
}

TEST(Service, SaycanReloadSaysSoWhenNoServiceAnswers) {
  const auto absent =
      saycan::test::run(saycan({"reload", "--domain", "95", "--robot-id", robot_id("absent"), "--timeout", "1"}));
  EXPECT_EQ(absent.exit, 2);
  EXPECT_NE(absent.err.find("saycan reload: no service for robot '" + robot_id("absent") + "' found within 1.0 s"),
            std::string::npos)
      << absent.err;
  EXPECT_EQ(saycan::test::run(saycan({"reload", "now", "--domain", "95"})).exit, 2);
}

// learn-skill writes a plugin directory's words while its service runs: SIGHUP takes them up.
TEST(Service, SighupReadsTheWordsLearnedForThePluggedInSkills) {
  SAYCAN_REQUIRE_MODEL();
  if (std::getenv("SAYCAN_TEST_MODEL")) GTEST_SKIP() << "the words were learned for the shipped model";
  const auto robot = robot_id("words");
  saycan::test::TempDir plugins;
  for (const char* file : {"household.so", "wipe_table.so"}) {
    std::filesystem::copy_file(std::filesystem::path(SAYCAN_BENCH_PLUGIN_DIR) / file, plugins / file);
  }
  auto service = serve(90, robot, {"--plugins", plugins.path().string()});
  Recorder r(90);
  ASSERT_TRUE(r.find(robot));
  // p_LM of the skill at the first step of the request of its own text.
  const auto first_step_lm = [&] {
    const auto id = r.send(robot, "wipe the table", 1);
    r.wait_final(id);
    const auto tables = r.tables(id);
    EXPECT_FALSE(tables.empty());
    for (const auto& row : tables.empty() ? std::vector<planner::ScoreRow>{} : tables.front().step.rows) {
      if (row.skill == "wipe the table") return row.lm;
    }
    return -1.0;
  };
  const double without = first_step_lm();
  std::filesystem::copy_file(std::filesystem::path(SAYCAN_BENCH_PLUGIN_DIR) / "saycan-lm.words",
                             plugins / "saycan-lm.words");
  service.send_signal(SIGHUP);
  ASSERT_TRUE(service.wait_for_output("reloaded", 30s)) << service.output();
  const double with = first_step_lm();
  // Its first step goes to the table, but the words already give the skill a thousand times
  // the mass (8.5e-6 against 0.015 measured).
  EXPECT_GE(without, 0.0);
  EXPECT_GT(with, 100.0 * without) << "p_LM " << without << " without the words, " << with << " with them";
}

TEST(Service, AFullQueueRejectsAndStoppingCancelsEverything) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("queue");
  auto service = serve(72, robot, {"--queue", "2", "--step-pause", "1"});
  Recorder r(72);
  ASSERT_TRUE(r.find(robot));
  const auto running = r.send(robot, "bring me a snack", 12, "affordance-only");
  ASSERT_TRUE(r.until([&] { return r.has_state(running, RequestState::running); }));
  std::vector<std::string> more;
  for (int i = 0; i < 4; ++i) more.push_back(r.send(robot, "bring me a drink", 12, "affordance-only"));
  ASSERT_TRUE(r.until([&] {
    for (const auto& id : more) {
      if (r.statuses(id).empty()) return false;
    }
    return true;
  }));
  EXPECT_EQ(r.statuses(more[0]).front().state, RequestState::accepted);
  EXPECT_EQ(r.statuses(more[1]).front().state, RequestState::accepted);
  for (int i = 2; i < 4; ++i) {
    const auto f = r.final(more[static_cast<std::size_t>(i)]);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->state, RequestState::rejected);
    EXPECT_NE(f->message.find("the queue is full: 2 requests are waiting"), std::string::npos) << f->message;
  }

  EXPECT_EQ(service.stop(), 0) << service.output();
  r.listen(500ms);
  for (const auto& id : {running, more[0], more[1]}) {
    const auto f = r.final(id);
    ASSERT_TRUE(f) << id;
    EXPECT_EQ(f->state, RequestState::canceled);
    EXPECT_NE(f->message.find("the service stopped"), std::string::npos) << f->message;
    EXPECT_EQ(r.finals(id), 1);
  }
  EXPECT_NE(service.output().find("stopped (SIGTERM)"), std::string::npos) << service.output();
}

TEST(Service, ARequestIdSentAgainRunsOnce) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("duplicate");
  saycan::test::TempDir dir;
  auto service = serve(73, robot, {"--log", dir.path().string()});
  Recorder r(73);
  ASSERT_TRUE(r.find(robot));
  const Instruction i{new_request_id(), robot, "bring me a snack", "", 3};
  r.submit(i);
  for (int k = 0; k < 3; ++k) r.client().send(i);
  const auto f = r.wait_final(i.request_id);
  r.client().send(i);
  r.listen(500ms);
  const auto states = states_of(r.statuses(i.request_id));
  EXPECT_EQ(std::count(states.begin(), states.end(), RequestState::accepted), 1);
  EXPECT_EQ(r.finals(i.request_id), 1);
  EXPECT_EQ(static_cast<int>(r.tables(i.request_id).size()), f.step);

  std::ifstream log(dir / (robot + ".jsonl"));
  int requests = 0, lines = 0;
  for (std::string line; std::getline(log, line); ++lines) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("request_id"), i.request_id);
    requests += j.at("event") == "request" ? 1 : 0;
  }
  EXPECT_EQ(requests, 1);
  EXPECT_EQ(lines, 4 + 2 * f.step) << "request, ACCEPTED, RUNNING, a step and a RUNNING per step, the final";
}

TEST(Service, AnExpiredRequestIdIsAnsweredWithAStatusThatSaysSo) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("expired");
  auto service = serve(85, robot);
  Recorder r(85);
  ASSERT_TRUE(r.find(robot));
  // Refused at once, so that 101 of them end quickly: the oldest is no longer kept on the topic.
  std::vector<Instruction> sent;
  for (int k = 0; k < 101; ++k) {
    sent.push_back({new_request_id(), robot, "", "", 0});
    r.submit(sent.back());
  }
  for (const auto& i : sent) ASSERT_TRUE(r.final(i.request_id)) << i.request_id;
  const auto& oldest = sent.front();
  r.client().send(oldest);
  ASSERT_TRUE(r.until([&] { return r.statuses(oldest.request_id).size() >= 2; }, 5s))
      << "a resent expired id went unanswered";
  const auto again = r.statuses(oldest.request_id).back();
  EXPECT_EQ(again.state, RequestState::rejected);
  EXPECT_NE(again.message.find("this request ended earlier (REJECTED after 0 steps); its final status had expired"),
            std::string::npos)
      << again.message;
  // It did not run again, and a request id still kept is not answered twice.
  EXPECT_FALSE(r.has_state(oldest.request_id, RequestState::accepted));
  r.client().send(sent.back());
  r.listen(500ms);
  EXPECT_EQ(r.statuses(sent.back().request_id).size(), 1u);
}

TEST(Service, WireTextIsEscapedInWhatTheServicePrints) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("escape");
  auto service = serve(86, robot);
  Recorder r(86);
  ASSERT_TRUE(r.find(robot));
  r.client().send({"\x1b]0;owned\x07", robot, "go to the table", "", 1});
  ASSERT_TRUE(service.wait_for_output("holds a character other than printable ASCII", 10s)) << service.output();
  const auto printed = service.output();
  EXPECT_EQ(printed.find('\x1b'), std::string::npos) << printed;
  EXPECT_NE(printed.find("\\x1b]0;owned\\x07"), std::string::npos) << printed;
}

TEST(Service, BadInputIsAnsweredAndNeverStopsTheService) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("bad-input");
  auto service = serve(74, robot);
  Recorder r(74);
  ASSERT_TRUE(r.find(robot));
  struct Case {
    Instruction instruction;
    std::string says;
  };
  std::vector<Case> cases = {
      {{new_request_id(), robot, "", "", 0}, "the instruction is empty"},
      {{new_request_id(), robot, "   \n\t ", "", 0}, "the instruction is empty"},
      {{new_request_id(), robot, std::string(1001, 'a'), "", 0}, "1001 bytes long"},
      {{new_request_id(), robot, "bring me a \xff\xfe snack", "", 0}, "not valid UTF-8"},
      {{new_request_id(), robot, "bring me a snack", "fastest", 0}, "unknown mode 'fastest'"},
      {{new_request_id(), robot, "bring me a snack", "", 500}, "the step limit 500 is out of range"},
      {{new_request_id(), robot, "bring me a snack", "", -1}, "the step limit -1 is out of range"},
      {{"not a uuid", robot, "bring me a snack", "", 0}, "other than printable ASCII"},
      {{std::string(65, 'x'), robot, "bring me a snack", "", 0}, "65 bytes long"},
  };
  for (const auto& c : cases) r.submit(c.instruction);
  // Unanswerable: no request id; not for this robot (another service's).
  r.client().send({"", robot, "bring me a snack", "", 0});
  const auto others = new_request_id();
  r.client().send({others, robot + "-other", "bring me a snack", "", 0});

  for (const auto& c : cases) {
    const auto f = r.wait_final(c.instruction.request_id, 5s);
    EXPECT_EQ(f.state, RequestState::rejected) << c.says;
    EXPECT_NE(f.message.find(c.says), std::string::npos) << f.message;
    EXPECT_EQ(r.statuses(c.instruction.request_id).size(), 1u);
  }
  EXPECT_TRUE(service.wait_for_output("ignored an instruction without a request id", 5s)) << service.output();

  const auto good = r.send(robot, "bring me a snack", 2);
  EXPECT_TRUE(is_final(r.wait_final(good).state));
  EXPECT_TRUE(r.statuses(others).empty());
  EXPECT_EQ(service.stop(), 0) << service.output();
}

TEST(Service, ALateJoinerSeesTheSkillsTheWorldAndPastStatuses) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("late");
  auto service = serve(75, robot);
  std::string id;
  Status final;
  {
    Recorder early(75);
    ASSERT_TRUE(early.find(robot));
    id = early.send(robot, "bring me a snack", 3);
    final = early.wait_final(id);
  }
  Recorder late(75);
  ASSERT_TRUE(late.until(
      [&] { return late.final(id).has_value() && late.skills().count(robot) && late.worlds().count(robot); }));
  EXPECT_EQ(late.final(id)->state, final.state);
  EXPECT_EQ(late.final(id)->message, final.message);
  EXPECT_EQ(late.skills().at(robot).skills.size(), 53u);
  EXPECT_EQ(late.skills().at(robot).skills.front().origin, "built-in");
  // The score tables of the run are still there (the last 64 steps per robot).
  ASSERT_TRUE(late.until([&] { return static_cast<int>(late.tables(id).size()) == final.step; }));
}

TEST(Service, TwoServicesShareADomainEachAnsweringForItsRobot) {
  SAYCAN_REQUIRE_MODEL();
  const auto a = robot_id("robot-a"), b = robot_id("robot-b");
  auto service_a = serve(76, a);
  auto service_b = serve(76, b);
  Recorder r(76);
  ASSERT_TRUE(r.until(
      [&] { return r.client().has_service(a) && r.client().has_service(b) && r.client().services_matched() == 2; }));
  const auto to_a = r.send(a, "bring me a snack", 3);
  const auto to_b = r.send(b, "bring me a drink", 3);
  const auto fa = r.wait_final(to_a), fb = r.wait_final(to_b);
  EXPECT_EQ(fa.robot_id, a);
  EXPECT_EQ(fb.robot_id, b);
  for (const auto& s : r.statuses(to_a)) EXPECT_EQ(s.robot_id, a);
  for (const auto& s : r.statuses(to_b)) EXPECT_EQ(s.robot_id, b);
  for (const auto& t : r.tables(to_a)) EXPECT_EQ(t.robot_id, a);
  for (const auto& t : r.tables(to_b)) EXPECT_EQ(t.robot_id, b);
  EXPECT_EQ(r.finals(to_a), 1);
  EXPECT_EQ(r.finals(to_b), 1);
  EXPECT_TRUE(r.skills().count(a) && r.skills().count(b));
  EXPECT_TRUE(r.worlds().count(a) && r.worlds().count(b));
}

TEST(Service, ARestartedServiceAnswersForWhatItsKilledPredecessorLeft) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("restart");
  saycan::test::TempDir dir;
  const std::vector<std::string> options = {"--log", dir.path().string(), "--step-pause", "2"};
  std::optional<ServeProcess> service;
  service.emplace(SAYCAN_BINARY, serve_options(77, robot, options));
  Recorder r(77);
  ASSERT_TRUE(r.find(robot));
  const auto finished = r.send(robot, "go to the table", 1);
  const auto past = r.wait_final(finished);
  const auto running = r.send(robot, "bring me a snack", 12, "affordance-only");
  ASSERT_TRUE(r.until([&] { return !r.tables(running).empty(); }));
  const auto waiting = r.send(robot, "bring me a fruit", 12, "affordance-only");
  ASSERT_TRUE(r.until([&] { return r.has_state(waiting, RequestState::accepted); }));
  service->kill();

  service.emplace(SAYCAN_BINARY, serve_options(77, robot, options));
  const auto f = r.wait_final(running, 10s);
  EXPECT_EQ(f.state, RequestState::failed);
  EXPECT_EQ(f.message, "service restarted during execution");
  EXPECT_EQ(f.step, 1);
  const auto w = r.wait_final(waiting, 10s);
  EXPECT_EQ(w.state, RequestState::failed);
  EXPECT_EQ(w.message, "service restarted before it ran");

  // A client that joins now still sees the past runs, and a resent request does not run again.
  Recorder late(77);
  ASSERT_TRUE(late.until([&] { return late.final(finished) && late.final(running) && late.final(waiting); }));
  EXPECT_EQ(late.final(finished)->state, past.state);
  EXPECT_EQ(late.final(running)->message, "service restarted during execution");
  late.client().send({running, robot, "bring me a snack", "affordance-only", 12});
  late.listen(500ms);
  EXPECT_EQ(late.finals(running), 1);
  EXPECT_FALSE(late.has_state(running, RequestState::running));
}

}  // namespace
}  // namespace saycan::service::test
