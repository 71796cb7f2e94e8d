#include "affordance/model_robot.hpp"

#include "affordance/file_error.hpp"
#include "sim/json_reader.hpp"

namespace saycan::affordance {

std::optional<sim::RobotIdentity> model_robot(const std::string& metadata) {
  const auto json = sim::try_parse_json(metadata);
  if (!json || !json->is_object() || !json->contains(kModelRobotKey)) return std::nullopt;
  return sim::robot_identity_from_json((*json)[kModelRobotKey]);
}

void require_model_robot(const std::filesystem::path& file, const std::string& metadata,
                         const sim::RobotIdentity& robot, const std::filesystem::path& profile) {
  const auto trained_for = model_robot(metadata);
  if (trained_for == robot) return;
  const std::string train = "train one for it with `tools/affordance/make_model.sh --robot " +
                            (profile.empty() ? std::string("PROFILE") : profile.string()) +
                            "` and name it in the profile (\"affordance\": \"FILE.uvfa\")";
  if (!trained_for)
    throw ModelFileError(file, "the model records no robot that it was trained for, so it cannot drive robot " +
                                   robot.describe() + "; " + train);
  throw ModelFileError(file, "the model was trained for robot " + trained_for->describe() + ", not for robot " +
                                 robot.describe() + " that this drives; give the model trained for it (--affordance " +
                                 "MODEL or the profile's \"affordance\"), or " + train);
}

}  // namespace saycan::affordance
