// Which affordance model a command that plans loads for its robot: --affordance, else the one
// the robot's profile names, found beside the profile; and that a model of another robot, or of
// none, is refused with both robots and how to train the right one, while the robot's own loads.
#include "cli/planner_loading.hpp"

#include "affordance/affordance_test_util.hpp"
#include "affordance/file_error.hpp"
#include "affordance/model_robot.hpp"
#include "sim/robot_identity.hpp"
#include "support/file_text.hpp"
#include "support/other_robot.hpp"
#include "support/scoped_env.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

namespace saycan::cli {
namespace {

using affordance_test::error_message;
using test::file_text;
using test::ScopedEnv;
using test::TempDir;

Args args_of(const std::vector<std::string>& words) { return Args(words, {kAffordanceOption}); }

// A model file of the shipped kitchen's features whose metadata is `metadata`.
std::filesystem::path write_model(const TempDir& dir, const std::string& name, const nlohmann::json& metadata) {
  const affordance::FeatureLayout layout(test::shipped_scene());
  affordance::UvfaShape shape;
  shape.state_dim = layout.state_size();
  shape.goal_dim = layout.goal_size();
  shape.state_hidden = shape.goal_hidden = {4};
  shape.embedding = 2;
  const auto file = dir / name;
  affordance::save_model(file, affordance::UvfaModel(shape, 1), layout.describe(), metadata.dump());
  return file;
}

class AffordanceLoading : public ::testing::Test {
 protected:
  TempDir dir_;
  ScopedEnv cache_{"SAYCAN_CACHE_DIR", (dir_ / "cache").string()};
  std::filesystem::path other_profile_ = test::write_other_robot(dir_);
  sim::Robot other_ = sim::Robot::load(other_profile_);
  affordance::FeatureLayout layout_{test::shipped_scene()};
};

TEST_F(AffordanceLoading, TheModelIsGivenOrTheProfilesOrTheProfileIsToldToNameOne) {
  EXPECT_EQ(affordance_model_file(args_of({"--affordance", "mine.uvfa"}), other_), "mine.uvfa");
  const std::string profile = other_profile_.string();
  EXPECT_EQ(error_message<std::runtime_error>([&] { affordance_model_file(args_of({}), other_); }),
            "robot profile '" + profile +
                "' names no affordance model: train one for the robot with `tools/affordance/make_model.sh --robot " +
                profile + "` and name it in the profile (\"affordance\": \"FILE.uvfa\"), or give --affordance MODEL");
  auto json = nlohmann::json::parse(file_text(other_profile_));
  json["affordance"] = "models/other_robot.uvfa";
  const auto named = dir_.write("other_robot/named.json", json.dump());
  EXPECT_EQ(affordance_model_file(args_of({}), sim::Robot::load(named)), dir_ / "other_robot/models/other_robot.uvfa");
  // The shipped profile names the shipped model, where it always was.
  EXPECT_EQ(std::filesystem::weakly_canonical(affordance_model_file(args_of({}), test::shipped_robot())),
            std::filesystem::weakly_canonical(SAYCAN_MODELS_DIR "/affordance.uvfa"));
}

TEST_F(AffordanceLoading, OnlyAModelTrainedForTheRobotLoads) {
  const auto shipped = sim::robot_identity(test::shipped_robot()), other = sim::robot_identity(other_);
  const auto own = write_model(dir_, "own.uvfa", {{affordance::kModelRobotKey, sim::robot_identity_json(other)}});
  EXPECT_NO_THROW(load_affordance_model(own, other_, layout_));

  const auto theirs =
      write_model(dir_, "theirs.uvfa", {{affordance::kModelRobotKey, sim::robot_identity_json(shipped)}});
  const std::string m =
      error_message<affordance::ModelFileError>([&] { load_affordance_model(theirs, other_, layout_); });
  EXPECT_EQ(m.rfind(theirs.string() + ": the model was trained for robot " + shipped.describe() + ", not for robot " +
                        other.describe() + " that this drives; ",
                    0),
            0u)
      << m;
  EXPECT_NE(m.find("make_model.sh --robot " + other_profile_.string() + "`"), std::string::npos) << m;

  const auto none = write_model(dir_, "none.uvfa", {{"recipe", "bce"}});
  EXPECT_NE(error_message<affordance::ModelFileError>([&] {
              load_affordance_model(none, other_, layout_);
            }).find("none.uvfa: the model records no robot that it was trained for"),
            std::string::npos);
}

}  // namespace
}  // namespace saycan::cli
