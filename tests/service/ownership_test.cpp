// One owner per robot id and per log directory: two real `saycan serve` processes, the second
// refused, naming the first.
#include "service_fixture.hpp"

#include "support/temp_dir.hpp"

namespace saycan::service::test {
namespace {

// What `saycan serve` printed when it would not start.
std::string refusal(const std::vector<std::string>& options) {
  try {
    ServeProcess second(SAYCAN_BINARY, options);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Ownership, ASecondServiceForTheSameRobotIdRefusesToStartAndNamesTheFirst) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("owned");
  auto first = serve(82, robot);
  const auto why = refusal(serve_options(82, robot));
  EXPECT_NE(why.find("saycan serve exited"), std::string::npos) << why;
  EXPECT_NE(why.find("robot id '" + robot + "' is already served on this DDS domain by saycan serve on host "),
            std::string::npos)
      << why;
  EXPECT_NE(why.find(", pid " + std::to_string(first.pid()) + ", since "), std::string::npos) << why;

  // The first serves on, alone: one final status, steps from one service.
  Recorder r(82);
  ASSERT_TRUE(r.find(robot));
  const auto id = r.send(robot, "go to the table", 2);
  r.wait_final(id);
  r.listen(300ms);
  EXPECT_EQ(r.finals(id), 1);
  EXPECT_EQ(r.statuses(id).front().state, RequestState::accepted);

  // Another robot id on the same domain is no conflict.
  auto other = serve(82, robot + "-other");
}

TEST(Ownership, AServiceKilledOnThisHostIsSucceededAtOnce) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("succeeded");
  std::optional<ServeProcess> service;
  service.emplace(SAYCAN_BINARY, serve_options(83, robot));
  service->kill();
  // Its DDS lease has not run out, but its process is gone.
  const auto began = Clock::now();
  service.emplace(SAYCAN_BINARY, serve_options(83, robot));
  EXPECT_LT(Clock::now() - began, 20s);
  Recorder r(83);
  ASSERT_TRUE(r.find(robot));
  EXPECT_EQ(r.wait_final(r.send(robot, "go to the table", 1)).robot_id, robot);
}

TEST(Ownership, TwoServicesNeverWriteOneLogDirectory) {
  SAYCAN_REQUIRE_MODEL();
  saycan::test::TempDir dir;
  const auto a = robot_id("log-a"), b = robot_id("log-b");
  auto first = serve(84, a, {"--log", dir.path().string()});
  const auto why = refusal(serve_options(84, b, {"--log", dir.path().string()}));
  EXPECT_NE(
      why.find("the log directory " + dir.path().string() + " is in use by saycan serve of robot " + a + " on host "),
      std::string::npos)
      << why;
  EXPECT_NE(why.find(", pid " + std::to_string(first.pid())), std::string::npos) << why;
  // Killed, the first lets go of the directory (the kernel drops its lock).
  first.kill();
  auto second = serve(84, b, {"--log", dir.path().string()});
}

}  // namespace
}  // namespace saycan::service::test
