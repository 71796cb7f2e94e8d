// The DDS Security documents saycan's permissions CA signs: one governance for the domain, and
// one permissions document per participant, naming what its role may publish and subscribe.
//
// Governance: no participant joins without authenticating (join access control), discovery and
// liveliness are encrypted, the command topics (instruction, cancel, reload, and every robot's
// ROS 2 instruction and cancel) are encrypted and signed, the state topics signed; every topic
// is access-controlled for reading and writing.
//
// Permissions, by role:
//   service    publishes status, score tables, skills, world and owner in its robot's partition
//              (robot_partition) and nowhere else; subscribes to instructions, cancels and
//              reloads, and to the owner topic in its own partition (another service of its
//              robot id); and on its robot's ROS 2 topics (rt/<robot id>/saycan/...,
//              service/ros2_names.hpp) publishes the same in the default partition and
//              subscribes to instructions and cancels
//   operator   publishes instructions, cancels and reloads in the default partition, on the
//              keyed topics, and instructions and cancels on every robot's ROS 2 ones, and with
//              cancel-any cancels in kCancelAnyPartition too; subscribes to every topic, every
//              partition
//   observer   subscribes to every topic, every partition; publishes nothing, so it may neither
//              send, cancel nor reload
#pragma once

#include <chrono>
#include <string>

namespace saycan::service {

enum class Role { service, operator_, observer };

Role parse_role(const std::string& name);
std::string role_name(Role role);

// A robot service's state topics go out in this partition; its permissions name it, so a service
// holding the permissions of one robot id cannot publish as another.
std::string robot_partition(const std::string& robot_id);
// Cancels written in this partition are honoured whoever sent the request; only the permissions
// of an operator with cancel-any allow writing there.
inline constexpr const char* kCancelAnyPartition = "saycan-cancel-any";

struct Grant {
  std::string subject;  // the identity certificate's subject, "CN=NAME,O=saycan"
  Role role = Role::observer;
  std::string robot_id;  // for the service role
  bool cancel_any = false;
  std::chrono::system_clock::time_point not_before, not_after;
};

std::string governance_xml();
std::string permissions_xml(const Grant& grant);

}  // namespace saycan::service
