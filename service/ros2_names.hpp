// Where a robot's ROS 2 topics are: rt/<robot id>/saycan/<name>, which a ROS 2 node sees as
// /<robot id>/saycan/<name>, the robot id a namespace as ROS 2 gives each robot one. A ROS 2
// name token is narrower than a plain name (service/plain_name.hpp): no '-' or '.', and no
// digit first, so a robot id that is not one has no ROS 2 topics.
#pragma once

#include <string>

namespace saycan::service {

// What a ROS 2 name token may be, for error messages.
inline constexpr const char* kRos2NameTokenRule = "letters, digits and '_', not a digit first";

inline bool is_ros2_name_token(const std::string& name) {
  return !name.empty() && (name.front() < '0' || name.front() > '9') &&
         name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") == std::string::npos;
}

// "rt/<robot_id>/saycan/<name>"; robot_id may be a DDS Security topic expression's "*".
inline std::string ros2_topic(const std::string& robot_id, const std::string& name) {
  return "rt/" + robot_id + "/saycan/" + name;
}

}  // namespace saycan::service
