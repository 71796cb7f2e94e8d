// A plugin whose loading crashes is loaded first in a `saycan plugin-check` child: the service
// skips it with the signal, serves the other plugins and stays up.
#include "service_fixture.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace saycan::service::test {
namespace {

TEST(PluginCrash, TheServiceSkipsAPluginWhoseLoadingCrashesAndStaysUp) {
  SAYCAN_REQUIRE_MODEL();
  const auto robot = robot_id("crashing-plugin");
  saycan::test::TempDir plugins;
  std::filesystem::copy_file(std::filesystem::path(SAYCAN_TEST_PLUGIN_DIR) / "crashing_entry.so",
                             plugins / "crashing_entry.so");
  std::filesystem::copy_file(std::filesystem::path(SAYCAN_PLUGIN_DIR) / "wipe_table.so", plugins / "wipe_table.so");
  auto service = serve(93, robot, {"--plugins", plugins.path().string()});
  ASSERT_TRUE(service.wait_for_output("crashing_entry.so: loading it crashed with signal", 60s)) << service.output();
  EXPECT_TRUE(service.wait_for_output("in a check process (saycan plugin-check", 10s)) << service.output();

  Recorder r(93);
  ASSERT_TRUE(r.find(robot, 60s)) << service.output();
  ASSERT_TRUE(r.until([&] { return r.skills().count(robot) && r.skills().at(robot).skills.size() == 54; }, 30s))
      << service.output();
  bool wipe = false;
  for (const auto& s : r.skills().at(robot).skills) wipe = wipe || s.text == "wipe the table";
  EXPECT_TRUE(wipe);
  EXPECT_EQ(service.stop(), 0) << service.output();
}

}  // namespace
}  // namespace saycan::service::test
