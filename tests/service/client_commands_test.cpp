// The client side as a user runs it: the saycan commands and the example C client, against a
// `saycan serve` process.
#include "service_fixture.hpp"

#include "support/program_run.hpp"

#include <nlohmann/json.hpp>

namespace saycan::service::test {
namespace {

using saycan::test::run;

TEST(ClientCommands, SendStatusScoresSkillsWorldAndCancel) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("commands");
  auto service = serve(78, robot);
  const std::vector<std::string> where = {"--domain", "78", "--robot-id", robot};

  auto send = saycan({"send", "bring me a snack", "--json", "--step-limit", "4"});
  send.insert(send.end(), where.begin(), where.end());
  const auto sent = run(send);
  const auto result = nlohmann::json::parse(sent.out);
  const std::string state = result.at("state");
  EXPECT_EQ(sent.exit, state == "SUCCEEDED" ? 0 : 1) << sent.err;
  const std::string id = result.at("request_id");
  EXPECT_EQ(result.at("robot_id"), robot);
  EXPECT_EQ(result.at("steps").size(), result.at("step").get<std::size_t>());
  EXPECT_EQ(result.at("steps").at(0).at("scores").size(), 53u);

  auto text = saycan({"send", "bring me a snack", "--step-limit", "2", "--mode", "affordance-only"});
  text.insert(text.end(), where.begin(), where.end());
  const auto shown = run(text);
  EXPECT_NE(shown.out.find("accepted by robot " + robot), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("step 1 "), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("▶"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("no 'done' within the step limit of 2"), std::string::npos) << shown.out;

  const auto rejected = run(saycan({"send", "", "--domain", "78", "--robot-id", robot}));
  EXPECT_EQ(rejected.exit, 2);
  EXPECT_NE(rejected.out.find("REJECTED: the instruction is empty"), std::string::npos) << rejected.out;
  EXPECT_EQ(rejected.err, "saycan send: REJECTED: the instruction is empty\n");

  const auto nobody =
      run(saycan({"send", "bring me a snack", "--domain", "78", "--robot-id", robot + "-absent", "--timeout", "1"}));
  EXPECT_EQ(nobody.exit, 2);
  EXPECT_EQ(nobody.err, "saycan send: no service for robot '" + robot + "-absent' found within 1.0 s\n");

  const auto status = run(saycan({"status", id, "--json", "--domain", "78"}));
  EXPECT_EQ(status.exit, 0) << status.err;
  EXPECT_EQ(nlohmann::json::parse(status.out).at("state"), state);
  const auto listing = run(saycan({"status", "--domain", "78", "--robot-id", robot}));
  EXPECT_NE(listing.out.find(id), std::string::npos) << listing.out;
  EXPECT_NE(listing.out.find("REQUEST"), std::string::npos) << listing.out;
  EXPECT_EQ(run(saycan({"status", new_request_id(), "--domain", "78", "--timeout", "2"})).exit, 1);

  const auto scores = run(saycan({"scores", "--json", "--request", id, "--domain", "78"}));
  EXPECT_EQ(nlohmann::json::parse(scores.out).at("tables").size(), result.at("step").get<std::size_t>()) << scores.out;

  const auto skills = run(saycan({"skills", "--service", "--robot-id", robot, "--json", "--domain", "78"}));
  EXPECT_EQ(nlohmann::json::parse(skills.out).at("skills").size(), 53u) << skills.err;
  const auto world = run(saycan({"world", "--service", "--robot-id", robot, "--json", "--domain", "78"}));
  const auto w = nlohmann::json::parse(world.out);
  EXPECT_EQ(w.at("robot_id"), robot);
  EXPECT_EQ(w.at("objects").size(), 15u);
  EXPECT_EQ(w.at("base").size(), 3u);

  const auto late_cancel = run(saycan({"cancel", id, "--domain", "78"}));
  EXPECT_EQ(late_cancel.exit, 1);
  EXPECT_NE(late_cancel.err.find("had already ended " + state), std::string::npos) << late_cancel.err;
}

TEST(ClientCommands, ControlCharactersFromTheWireArePrintedEscaped) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("escaped");
  auto service = serve(87, robot);
  const std::string text = "go to the \x1b[2J\x1b]0;owned\x07table\xe2\x80\xae";
  const auto sent = run(saycan({"send", text, "--step-limit", "1", "--domain", "87", "--robot-id", robot}));
  EXPECT_EQ(sent.out.find('\x1b'), std::string::npos) << sent.out;
  const auto id = sent.out.substr(sent.out.find("request ") + 8, 36);

  const auto shown = run(saycan({"status", id, "--domain", "87"}));
  EXPECT_EQ(shown.exit, 0) << shown.err;
  EXPECT_EQ(shown.out.find('\x1b'), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find("go to the \\x1b[2J\\x1b]0;owned\\x07table\\u202e"), std::string::npos) << shown.out;
  const auto listing = run(saycan({"status", "--domain", "87", "--robot-id", robot}));
  EXPECT_EQ(listing.out.find('\x1b'), std::string::npos) << listing.out;
  EXPECT_NE(listing.out.find("\\x1b[2J"), std::string::npos) << listing.out;
  const auto json = run(saycan({"status", id, "--json", "--domain", "87"}));
  EXPECT_EQ(nlohmann::json::parse(json.out).at("instruction"), "go to the \\x1b[2J\\x1b]0;owned\\x07table\\u202e")
      << json.out;
}

TEST(ClientCommands, CancelStopsARunningRequest) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("cancel-command");
  auto service = serve(79, robot, {"--step-pause", "1"});
  Recorder r(79);
  ASSERT_TRUE(r.find(robot));
  const auto id = r.send(robot, "bring me a snack", 12, "affordance-only");
  ASSERT_TRUE(r.until([&] { return r.has_state(id, RequestState::running); }));
  const auto canceled = run(saycan({"cancel", id, "--domain", "79"}));
  EXPECT_EQ(canceled.exit, 0) << canceled.err;
  EXPECT_NE(canceled.out.find(id + " CANCELED"), std::string::npos) << canceled.out;
}

TEST(ClientCommands, TheExampleCClientTalksToTheService) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("c-client");
  auto service = serve(80, robot);
  const auto c = run({SAYCAN_C_CLIENT, "-d", "80", "-r", robot, "bring me a snack"});
  EXPECT_TRUE(c.exit == 0 || c.exit == 1) << c.out << c.err;
  EXPECT_NE(c.out.find("step 1: "), std::string::npos) << c.out;
  EXPECT_TRUE(c.out.find("SUCCEEDED: ") != std::string::npos || c.out.find("FAILED: ") != std::string::npos) << c.out;
  const auto rejected = run({SAYCAN_C_CLIENT, "-d", "80", "-r", robot, ""});
  EXPECT_EQ(rejected.exit, 2);
  EXPECT_NE(rejected.out.find("REJECTED: the instruction is empty"), std::string::npos) << rejected.out;
}

}  // namespace
}  // namespace saycan::service::test
