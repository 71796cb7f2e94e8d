// The robot a model records: read from its metadata, kept when learn-skill rewrites it, and a
// model for another robot or for none refused with both robots and how to make the right one.
#include "affordance/model_robot.hpp"

#include "affordance/file_error.hpp"
#include "affordance/learned_skill.hpp"
#include "affordance_test_util.hpp"

#include <gtest/gtest.h>

namespace {

using namespace saycan::affordance;
using affordance_test::error_message;
using saycan::sim::RobotIdentity;

const RobotIdentity kShipped{"saycan_robot", "de1a722063c4d122"};
const RobotIdentity kPanda{"panda", "0123456789abcdef"};
const std::string kMetadata = R"({"recipe": "bce", "robot": {"name": "panda", "digest": "0123456789abcdef"}})";

TEST(ModelRobot, IsReadFromTheMetadata) {
  EXPECT_EQ(model_robot(kMetadata), kPanda);
  EXPECT_FALSE(model_robot(R"({"recipe": "bce", "seed": 1})"));
  EXPECT_FALSE(model_robot(R"({"robot": "panda"})"));
  EXPECT_FALSE(model_robot("trained by hand"));
  EXPECT_FALSE(model_robot(""));
}

TEST(ModelRobot, LearningASkillKeepsIt) {
  const std::string learned = with_learned_embedding(kMetadata, "wipe the table", Eigen::VectorXf::Ones(4));
  EXPECT_EQ(model_robot(learned), kPanda);
  EXPECT_EQ(learned_embeddings(learned).count("wipe the table"), 1u);
}

TEST(ModelRobot, DrivesOnlyItsOwnRobot) {
  EXPECT_NO_THROW(require_model_robot("panda.uvfa", kMetadata, kPanda, "panda/panda.json"));
  EXPECT_EQ(error_message<ModelFileError>(
                [&] { require_model_robot("panda.uvfa", kMetadata, kShipped, "models/robot/saycan_robot.json"); }),
            "panda.uvfa: the model was trained for robot panda (digest 0123456789abcdef), not for robot saycan_robot "
            "(digest de1a722063c4d122) that this drives; give the model trained for it (--affordance MODEL or the "
            "profile's \"affordance\"), or train one for it with `tools/affordance/make_model.sh --robot "
            "models/robot/saycan_robot.json` and name it in the profile (\"affordance\": \"FILE.uvfa\")");
  // The same name and another digest is another robot: its URDF or meshes changed since.
  const RobotIdentity edited{"panda", "fedcba9876543210"};
  EXPECT_NE(error_message<ModelFileError>([&] {
              require_model_robot("panda.uvfa", kMetadata, edited, "p.json");
            }).find("trained for robot panda (digest 0123456789abcdef), not for robot panda (digest fedcba9876543210)"),
            std::string::npos);
}

TEST(ModelRobot, AModelThatRecordsNoRobotDrivesNone) {
  EXPECT_EQ(error_message<ModelFileError>(
                [&] { require_model_robot("old.uvfa", R"({"recipe": "bce"})", kShipped, "robot/saycan_robot.json"); }),
            "old.uvfa: the model records no robot that it was trained for, so it cannot drive robot saycan_robot "
            "(digest de1a722063c4d122); train one for it with `tools/affordance/make_model.sh --robot "
            "robot/saycan_robot.json` and name it in the profile (\"affordance\": \"FILE.uvfa\")");
}

}  // namespace
