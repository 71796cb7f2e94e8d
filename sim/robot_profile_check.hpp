// What a robot profile says, checked against the URDF it names: the mistakes a profile can
// make are silent otherwise (a finger joint that is the elbow shuts the arm when the gripper
// closes; a joint velocity of 0 times every motion as instant), so each is refused with the
// profile's file, the key, the bad value and what is allowed.
#pragma once

#include "sim/kinematic_chain.hpp"
#include "sim/robot.hpp"
#include "sim/robot_model.hpp"

#include <filesystem>

namespace saycan::sim {

// Throws SimError, e.g. "saycan_robot.json: gripper.closed: 0.2 is outside the limits of
// left_finger_joint in saycan_robot.urdf, [0, 0.05]".
// `profile_file` names the profile in the errors; empty for a profile made in code.
void check_profile(const RobotProfile& profile, const std::filesystem::path& profile_file, const RobotModel& model,
                   const KinematicChain& arm);

}  // namespace saycan::sim
