// DDS Security over real DDS on loopback: identities issued by the code `saycan security` runs,
// a secured `saycan serve`, and clients in this process with identities of their own (each on a
// domain of its own, 100 to 106, 113, 152 and 153).
#include "service/ros2_names.hpp"
#include "service/security_authority.hpp"
#include "service/security_documents.hpp"
#include "service/security_files.hpp"
#include "service/security_identity.hpp"
#include "service/wire.hpp"
#include "service_fixture.hpp"
#include "support/program_run.hpp"
#include "support/scoped_env.hpp"

#include <dds/security/dds_security_api_defs.h>
#include <nlohmann/json.hpp>

#include <thread>

namespace saycan::service::test {
namespace {

namespace files = security_files;
using saycan::test::run;
using std::chrono::system_clock;

// A CA directory with the identities the tests join with: the service of `robot`, the service
// of another robot, operators alice and bob, an operator holding cancel-any and an observer.
// Each identity a test plays joins from a process of its own, as its user would: a `saycan`
// command, or this one.
class Secured : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("saycan-security-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    init_authority(dir_, std::chrono::days(1));
    issue("svc", Role::service, robot_);
    issue("other-svc", Role::service, other_robot_);
    issue("alice", Role::operator_);
    issue("bob", Role::operator_);
    issue("boss", Role::operator_, "", true);
    issue("olga", Role::observer);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  void issue(const std::string& name, Role role, const std::string& robot = "", bool cancel_any = false,
             system_clock::time_point not_before = system_clock::now() - std::chrono::minutes(5),
             system_clock::time_point not_after = system_clock::now() + std::chrono::hours(24)) {
    add_identity(dir_, {name, role, robot, cancel_any, not_before, not_after});
  }
  SecurityIdentity id(const std::string& name) const { return {dir_, name}; }
  ServeProcess secured_service(dds_domainid_t domain, std::vector<std::string> extra = {}) {
    extra.insert(extra.end(), {"--security", id("svc").text()});
    return serve(domain, robot_, extra);
  }

  std::filesystem::path dir_;
  // ROS 2 name tokens, so that the service serves its ROS 2 topics too, under its permissions.
  const std::string robot_ = "secured_" + std::to_string(::getpid());
  const std::string other_robot_ = "other_" + std::to_string(::getpid());
};

// A topic of the robot's ROS 2 topics (service/ros2_mirror.hpp), as a ROS 2 node has it.
template <class Sample>
dds::Topic<Sample> ros2_topic_of(const dds::Participant& participant, const dds_topic_descriptor_t& descriptor,
                                 const std::string& robot, const std::string& name) {
  return dds::Topic<Sample>(participant, descriptor, ros2_topic(robot, name), command_qos());
}

bool refused_by_security(const std::function<void()>& create) {
  try {
    create();
  } catch (const dds::DdsError& e) {
    return std::string(e.what()).find("Not Allowed By Security") != std::string::npos;
  }
  return false;
}

TEST_F(Secured, AParticipantWithoutACertificateSeesNoServiceAndCannotSend) {
  SAYCAN_REQUIRE_MODEL();
  auto service = secured_service(100);
  Recorder alice(100, id("alice"));
  ASSERT_TRUE(alice.find(robot_));

  const auto sent =
      run(saycan({"send", "bring me the apple", "--domain", "100", "--robot-id", robot_, "--timeout", "3"}));
  EXPECT_EQ(sent.exit, 2) << sent.err;
  EXPECT_NE(sent.err.find("no service for robot"), std::string::npos) << sent.err;
  const auto listed = run(saycan({"status", "--domain", "100", "--timeout", "2", "--json"}));
  EXPECT_EQ(listed.out.find(robot_), std::string::npos) << listed.out;

  // A certificate and permissions from another CA are no better than none.
  const auto elsewhere = dir_ / "elsewhere";
  init_authority(elsewhere, std::chrono::days(1));
  add_identity(elsewhere, {"mallory", Role::operator_, "", true, system_clock::now() - 1h, system_clock::now() + 1h});
  const auto mallory = run(saycan({"send", "bring me the apple", "--domain", "100", "--robot-id", robot_, "--timeout",
                                   "3", "--security", (elsewhere / "mallory").string()}));
  EXPECT_EQ(mallory.exit, 2) << mallory.err;
  EXPECT_NE(mallory.err.find("no service for robot"), std::string::npos) << mallory.err;
}

TEST_F(Secured, AnObserverReadsScoreTablesButCannotSendOrCancel) {
  SAYCAN_REQUIRE_MODEL();
  auto service = secured_service(101);
  Recorder olga(101, id("olga"));
  ASSERT_TRUE(olga.until([&] { return olga.skills().count(robot_) != 0; }));
  const auto sent = run(saycan({"send", "bring me the apple", "--domain", "101", "--robot-id", robot_, "--step-limit",
                                "3", "--json", "--security", id("alice").text()}));
  const auto request = nlohmann::json::parse(sent.out).at("request_id").get<std::string>();
  EXPECT_TRUE(olga.until([&] { return !olga.tables(request).empty() && olga.final(request).has_value(); }, 30s));

  const auto refused = run(
      saycan({"send", "bring me the apple", "--domain", "101", "--robot-id", robot_, "--security", id("olga").text()}));
  EXPECT_EQ(refused.exit, 1);
  EXPECT_NE(refused.err.find("permissions do not allow sending instructions"), std::string::npos) << refused.err;
  EXPECT_THROW(olga.client().send({new_request_id(), robot_, "bring me the apple", "", 0}), std::runtime_error);
  EXPECT_THROW(olga.client().cancel({request, robot_}), std::runtime_error);
  // Its permissions, not only the client, forbid it: DDS refuses it the writers.
  const dds::Participant participant(101, participant_qos(id("olga")));
  const Topics topics(participant);
  EXPECT_TRUE(refused_by_security(
      [&] { dds::Writer<saycan_msg_dds__Instruction_>(participant, topics.instruction, command_qos()); }));
  EXPECT_TRUE(
      refused_by_security([&] { dds::Writer<saycan_msg_dds__Cancel_>(participant, topics.cancel, command_qos()); }));
}

TEST_F(Secured, OnlyAnOperatorMayAskAServiceToReload) {
  SAYCAN_REQUIRE_MODEL();
  saycan::test::TempDir plugins;
  auto service = secured_service(113, {"--plugins", plugins.path().string()});
  const auto reload_as = [&](const std::string& name) {
    return run(saycan({"reload", "--domain", "113", "--robot-id", robot_, "--security", id(name).text()}));
  };

  const auto by_alice = reload_as("alice");
  EXPECT_EQ(by_alice.exit, 0) << by_alice.err;
  EXPECT_NE(by_alice.out.find("reloaded, 53 skills"), std::string::npos) << by_alice.out;
  ASSERT_TRUE(service.wait_for_output("saycan serve: reloaded", 10s)) << service.output();

  const auto by_olga = reload_as("olga");
  EXPECT_EQ(by_olga.exit, 1);
  EXPECT_NE(by_olga.err.find("permissions do not allow reloading"), std::string::npos) << by_olga.err;
  // Its permissions, not only the client, forbid it: DDS refuses it the writer.
  const dds::Participant participant(113, participant_qos(id("olga")));
  const auto topic = reload_topic(participant);
  EXPECT_TRUE(refused_by_security([&] { dds::Writer<saycan_msg_dds__Reload_>(participant, topic, command_qos()); }));
  // The service reloaded once, for the operator.
  const auto output = service.output();
  EXPECT_EQ(output.find("saycan serve: reloaded"), output.rfind("saycan serve: reloaded")) << output;
}

TEST_F(Secured, AnOperatorCannotCancelAnotherOperatorsRequest) {
  SAYCAN_REQUIRE_MODEL();
  auto service = secured_service(102, {"--step-pause", "2"});
  Recorder alice(102, id("alice"));
  ASSERT_TRUE(alice.find(robot_));
  const auto cancel_as = [&](const std::string& request, const std::string& name) {
    return run(saycan({"cancel", request, "--domain", "102", "--robot-id", robot_, "--security", id(name).text()}));
  };

  const auto first = alice.send(robot_, "bring me the apple");
  const auto by_bob = cancel_as(first, "bob");
  EXPECT_EQ(by_bob.exit, 1);
  EXPECT_NE(by_bob.err.find("refused to cancel " + first + ": it came from another identity"), std::string::npos)
      << by_bob.err;
  alice.listen(200ms);
  EXPECT_FALSE(alice.final(first).has_value());
  bool told = false;
  for (const auto& s : alice.statuses(first)) told = told || is_cancel_refusal(s);
  EXPECT_TRUE(told);

  // The identity that sent it may, from another process.
  const auto by_alice = cancel_as(first, "alice");
  EXPECT_EQ(by_alice.exit, 0) << by_alice.err;
  EXPECT_EQ(alice.wait_final(first).state, RequestState::canceled);

  // So may an operator holding cancel-any.
  const auto second = alice.send(robot_, "bring me the apple");
  const auto by_boss = cancel_as(second, "boss");
  EXPECT_EQ(by_boss.exit, 0) << by_boss.err;
  EXPECT_EQ(alice.wait_final(second).state, RequestState::canceled);
}

TEST_F(Secured, AForgedStatusFromANonServiceIdentityNeverReachesAClient) {
  SAYCAN_REQUIRE_MODEL();
  auto service = secured_service(103);

  // Another robot's service may write only in its own robot's partition, and what it writes
  // there about this robot is dropped; what it says of its own robot arrives.
  const dds::Participant other(103, participant_qos(id("other-svc")));
  const Topics topics(other);
  const dds::Publisher this_partition(other, dds::Qos().partitions({robot_partition(robot_)}));
  EXPECT_TRUE(
      refused_by_security([&] { dds::Writer<saycan_msg_dds__Status_>(this_partition, topics.status, state_qos(1)); }));
  EXPECT_TRUE(refused_by_security([&] { dds::Writer<saycan_msg_dds__Status_>(other, topics.status, state_qos(1)); }));
  const dds::Publisher own_partition(other, dds::Qos().partitions({robot_partition(other_robot_)}));
  const dds::Writer<saycan_msg_dds__Status_> writer(own_partition, topics.status, state_qos(8));
  const Status forged{new_request_id(), robot_, RequestState::succeeded, 1, "forged", "bring me the apple"};
  const Status own{new_request_id(), other_robot_, RequestState::succeeded, 1, "its own", "bring me the apple"};
  write(writer, forged);
  write(writer, own);

  const auto heard = run(saycan({"status", "--domain", "103", "--robot-id", robot_, "--json", "--timeout", "10",
                                 "--security", id("alice").text()}));
  const auto everything =
      run(saycan({"status", "--domain", "103", "--json", "--timeout", "10", "--security", id("alice").text()}));
  EXPECT_EQ(heard.exit, 0) << heard.err;
  EXPECT_EQ(heard.out.find(forged.request_id), std::string::npos) << heard.out;
  EXPECT_EQ(everything.out.find(forged.request_id), std::string::npos) << everything.out;
  EXPECT_NE(everything.out.find(own.request_id), std::string::npos) << everything.out;
}

// Alone in its process: a second identity there would be checked against the first one's
// permissions (service/README.md, "One identity per process").
TEST_F(Secured, AnOperatorHasNoWriterToForgeAStatusWith) {
  const dds::Participant bob(106, participant_qos(id("bob")));
  const Topics topics(bob);
  EXPECT_TRUE(refused_by_security([&] { dds::Writer<saycan_msg_dds__Status_>(bob, topics.status, state_qos(1)); }));
  const dds::Publisher in_partition(bob, dds::Qos().partitions({robot_partition(robot_)}));
  EXPECT_TRUE(
      refused_by_security([&] { dds::Writer<saycan_msg_dds__Status_>(in_partition, topics.status, state_qos(1)); }));
  EXPECT_TRUE(refused_by_security(
      [&] { dds::Writer<saycan_msg_dds__ScoreTable_>(in_partition, topics.score_table, state_qos(1)); }));
  // What it may write, it can.
  EXPECT_NO_THROW(dds::Writer<saycan_msg_dds__Instruction_>(bob, topics.instruction, command_qos()));
}

TEST_F(Secured, AnIdentityInCycloneddsUriIsHeldToItsRoleAsOneGivenBySecurity) {
  SAYCAN_REQUIRE_MODEL();
  const char* uri = std::getenv("CYCLONEDDS_URI");
  const auto with = [&](const std::string& name) {
    return (uri != nullptr ? std::string(uri) + "," : std::string()) + "file://" +
           files::cyclone_config(dir_, name).string();
  };
  std::optional<ServeProcess> service;
  {
    const saycan::test::ScopedEnv env("CYCLONEDDS_URI", with("svc"));
    service.emplace(SAYCAN_BINARY, serve_options(105, robot_, {"--step-pause", "2"}));
  }
  Recorder alice(105, id("alice"));
  ASSERT_TRUE(alice.find(robot_));
  const auto request = alice.send(robot_, "bring me the apple");
  saycan::test::Run by_bob;
  {
    const saycan::test::ScopedEnv env("CYCLONEDDS_URI", with("bob"));
    by_bob = run(saycan({"cancel", request, "--domain", "105", "--robot-id", robot_}));
  }
  EXPECT_EQ(by_bob.exit, 1);
  EXPECT_NE(by_bob.err.find("refused to cancel " + request), std::string::npos) << by_bob.err;
  alice.cancel(request, robot_);
  EXPECT_EQ(alice.wait_final(request).state, RequestState::canceled);

  // A DDS program that knows nothing of saycan's security joins with it too.
  saycan::test::Run c_client;
  {
    const saycan::test::ScopedEnv env("CYCLONEDDS_URI", with("alice"));
    c_client = run({SAYCAN_C_CLIENT, "-d", "105", "-r", robot_, "go to the table"});
  }
  EXPECT_NE(c_client.out.find("SUCCEEDED"), std::string::npos) << c_client.out << c_client.err;
}

TEST_F(Secured, AnOperatorIsServedOnTheRos2TopicsButHasNoWriterToForgeAStatusThere) {
  SAYCAN_REQUIRE_MODEL();
  auto service = secured_service(152);
  const dds::Participant bob(152, participant_qos(id("bob")));
  const auto status =
      ros2_topic_of<saycan_msgs_msg_dds__Status_>(bob, saycan_msgs_msg_dds__Status__desc, robot_, "status");
  const auto instruction = ros2_topic_of<saycan_msgs_msg_dds__Instruction_>(bob, saycan_msgs_msg_dds__Instruction__desc,
                                                                            robot_, "instruction");
  EXPECT_TRUE(refused_by_security([&] { dds::Writer<saycan_msgs_msg_dds__Status_>(bob, status, state_qos(1)); }));

  const dds::Reader<saycan_msgs_msg_dds__Status_> statuses(bob, status, command_qos());
  const dds::Writer<saycan_msgs_msg_dds__Instruction_> writer(bob, instruction, command_qos());
  saycan_msgs_msg_dds__Instruction_ sample{};
  const std::string request = new_request_id();
  sample.request_id = const_cast<char*>(request.c_str());
  sample.text = const_cast<char*>("go to the table");
  sample.mode = const_cast<char*>("");
  sample.step_limit = 2;
  std::string final_state;
  const auto deadline = Clock::now() + 60s;
  while (final_state.empty() && Clock::now() < deadline) {
    if (writer.matched_readers() > 0) writer.write(sample);  // a resend runs once
    std::this_thread::sleep_for(500ms);
    statuses.take([&](const saycan_msgs_msg_dds__Status_& s) {
      if (s.request_id != request) return;
      if (const auto state = parse_state(s.state); state && is_final(*state)) final_state = s.state;
    });
  }
  EXPECT_FALSE(final_state.empty()) << "no final status of " << request << " on " << ros2_topic(robot_, "status");
}

// Alone in its process, as above. Another robot's topic is not even one it may create.
TEST_F(Secured, AServiceMayWriteOnlyItsOwnRobotsRos2Topics) {
  const dds::Participant other(153, participant_qos(id("other-svc")));
  EXPECT_TRUE(refused_by_security([&] {
    const auto this_robot =
        ros2_topic_of<saycan_msgs_msg_dds__Status_>(other, saycan_msgs_msg_dds__Status__desc, robot_, "status");
    dds::Writer<saycan_msgs_msg_dds__Status_>(other, this_robot, state_qos(1));
  }));
  const auto own_robot =
      ros2_topic_of<saycan_msgs_msg_dds__Status_>(other, saycan_msgs_msg_dds__Status__desc, other_robot_, "status");
  EXPECT_NO_THROW(dds::Writer<saycan_msgs_msg_dds__Status_>(other, own_robot, state_qos(1)));
}

TEST_F(Secured, AnExpiredOrWronglySignedCertificateIsRefusedNamingTheCause) {
  issue("late", Role::operator_, "", false, system_clock::now() - std::chrono::hours(72),
        system_clock::now() - std::chrono::hours(24));
  const auto elsewhere = dir_ / "elsewhere";
  init_authority(elsewhere, std::chrono::days(1));
  add_identity(elsewhere, {"mallory", Role::operator_, "", false, system_clock::now() - 1h, system_clock::now() + 1h});
  for (const auto& file : {files::certificate(elsewhere, "mallory"), files::key(elsewhere, "mallory"),
                           files::permissions(elsewhere, "mallory")}) {
    std::filesystem::copy_file(file, dir_ / file.filename());
  }
  // bob's certificate with permissions that another permissions CA signed.
  issue("forger", Role::operator_);
  add_identity(elsewhere, {"forger", Role::operator_, "", true, system_clock::now() - 1h, system_clock::now() + 1h});
  std::filesystem::copy_file(files::permissions(elsewhere, "forger"), files::permissions(dir_, "forger"),
                             std::filesystem::copy_options::overwrite_existing);

  const auto refusal = [&](const std::string& name) {
    try {
      participant_qos(id(name));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("late").find("late.pem expired on"), std::string::npos) << refusal("late");
  EXPECT_NE(refusal("mallory").find("mallory.pem is not signed by the identity CA"), std::string::npos)
      << refusal("mallory");
  EXPECT_NE(refusal("forger").find("forger.permissions.p7s is not signed by the permissions CA"), std::string::npos)
      << refusal("forger");
  EXPECT_NE(refusal("nobody").find("no identity certificate"), std::string::npos) << refusal("nobody");

  // DDS itself refuses them too, given the files without the check.
  const auto joins_with = [&](const std::string& name) {
    auto qos = participant_qos(id("alice"));
    qos.property(DDS_SEC_PROP_AUTH_IDENTITY_CERT, "file:" + files::certificate(dir_, name).string());
    qos.property(DDS_SEC_PROP_AUTH_PRIV_KEY, "file:" + files::key(dir_, name).string());
    qos.property(DDS_SEC_PROP_ACCESS_PERMISSIONS, "file:" + files::permissions(dir_, name).string());
    const dds_entity_t participant = dds_create_participant(104, qos.get(), nullptr);
    if (participant > 0) dds_delete(participant);
    return participant > 0;
  };
  EXPECT_TRUE(joins_with("bob"));
  EXPECT_FALSE(joins_with("late"));
  EXPECT_FALSE(joins_with("mallory"));
  EXPECT_FALSE(joins_with("forger"));

  // And a service started with one says why and exits.
  if (!std::filesystem::exists(test_model())) return;
  try {
    const auto late = serve(104, robot_, {"--security", id("late").text()});
    ADD_FAILURE() << "a service started with an expired certificate";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expired on"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace saycan::service::test
