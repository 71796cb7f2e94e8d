#include "service/security_documents.hpp"

#include "service/ros2_names.hpp"
#include "service/topics.hpp"

#include <ctime>
#include <stdexcept>
#include <vector>

namespace saycan::service {
namespace {

using Names = std::vector<std::string>;

// An operator's to write, a service's to read: the reload topic's rules are the cancel topic's
// (but the cancel-any partition, which is for cancels only).
const Names kCommandTopics = {"rt/saycan/instruction", "rt/saycan/cancel", kReloadTopic};
const Names kStateTopics = {"rt/saycan/status", "rt/saycan/score_table", "rt/saycan/skills", "rt/saycan/world"};
const std::string kOwnerTopic = "rt/saycan/owner";

// The ROS 2 topics of one robot (service/ros2_mirror.hpp), or of every robot for "*".
Names ros2_topics(const std::string& robot_id, const Names& names) {
  Names topics;
  for (const auto& n : names) topics.push_back(ros2_topic(robot_id, n));
  return topics;
}
const Names kRos2Commands = {"instruction", "cancel"};
const Names kRos2State = {"status", "score_table", "skills", "world", "owner"};

// Every domain the access control plugin accepts in a document (0 to 230; DDS allows 232).
constexpr const char* kDomains = "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

std::string topic_rule(const std::string& expression, const char* protection) {
  return std::string("        <topic_rule>\n") + "          <topic_expression>" + expression +
         "</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>" +
         protection +
         "</metadata_protection_kind>\n"
         "          <data_protection_kind>" +
         protection +
         "</data_protection_kind>\n"
         "        </topic_rule>\n";
}

// A publish or subscribe block: these topics, in these partitions ("" is the default one).
std::string criteria(const char* kind, const Names& topics, const Names& partitions) {
  std::string xml = std::string("        <") + kind + ">\n          <topics>";
  for (const auto& t : topics) xml += "<topic>" + t + "</topic>";
  xml += "</topics>\n          <partitions>";
  for (const auto& p : partitions) xml += "<partition>" + p + "</partition>";
  return xml + "</partitions>\n        </" + kind + ">\n";
}

std::string utc_text(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

}  // namespace

Role parse_role(const std::string& name) {
  if (name == "service") return Role::service;
  if (name == "operator") return Role::operator_;
  if (name == "observer") return Role::observer;
  throw std::invalid_argument("unknown role '" + name + "' (service, operator or observer)");
}

std::string role_name(Role role) {
  switch (role) {
    case Role::service: return "service";
    case Role::operator_: return "operator";
    case Role::observer: return "observer";
  }
  return "";
}

std::string robot_partition(const std::string& robot_id) { return "saycan-robot-" + robot_id; }

std::string governance_xml() {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      "xsi:noNamespaceSchemaLocation=\"https://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
      "  <domain_access_rules>\n"
      "    <domain_rule>\n"
      "      " +
      std::string(kDomains) +
      "\n"
      "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
      "      <enable_join_access_control>true</enable_join_access_control>\n"
      "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
      "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
      "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
      "      <topic_access_rules>\n";
  for (const auto& t : kCommandTopics) xml += topic_rule(t, "ENCRYPT");
  for (const auto& t : ros2_topics("*", kRos2Commands)) xml += topic_rule(t, "ENCRYPT");
  // Everything else is readable by any permitted reader, but only its permitted writers can
  // have written it.
  xml += topic_rule("*", "SIGN");
  return xml +
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

std::string permissions_xml(const Grant& grant) {
  std::string rules;
  // Operators and observers may read everything, every robot's: their readers ask for every
  // partition. (Every participant creates the seven topics of Topics, and the service and
  // `saycan reload` the reload topic, and may create only those its permissions name.)
  const auto read_all = [&] {
    auto read = kCommandTopics;
    read.insert(read.end(), kStateTopics.begin(), kStateTopics.end());
    read.push_back(kOwnerTopic);
    for (const auto& names : {kRos2Commands, kRos2State}) {
      const auto every_robot = ros2_topics("*", names);
      read.insert(read.end(), every_robot.begin(), every_robot.end());
    }
    rules += criteria("subscribe", read, {"*"});
  };
  switch (grant.role) {
    case Role::service: {
      const auto own = robot_partition(grant.robot_id);
      auto published = kStateTopics;
      published.push_back(kOwnerTopic);
      rules += criteria("publish", published, {own});
      rules += criteria("subscribe", {kOwnerTopic}, {own});
      rules += criteria("subscribe", kCommandTopics, {"", kCancelAnyPartition});
      // Its ROS 2 topics name its robot, so they need no partition of their own to bind it.
      rules += criteria("publish", ros2_topics(grant.robot_id, kRos2State), {""});
      rules += criteria("subscribe", ros2_topics(grant.robot_id, kRos2Commands), {"", kCancelAnyPartition});
      break;
    }
    case Role::operator_:
      rules += criteria("publish", kCommandTopics, {""});
      rules += criteria("publish", ros2_topics("*", kRos2Commands), {""});
      if (grant.cancel_any)
        rules += criteria("publish", {kCommandTopics[1], ros2_topic("*", "cancel")}, {kCancelAnyPartition});
      read_all();
      break;
    case Role::observer: read_all(); break;
  }
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"https://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
         "    <grant name=\"" +
         role_name(grant.role) +
         "\">\n"
         "      <subject_name>" +
         grant.subject +
         "</subject_name>\n"
         "      <validity><not_before>" +
         utc_text(grant.not_before) + "</not_before><not_after>" + utc_text(grant.not_after) +
         "</not_after></validity>\n"
         "      <allow_rule>\n"
         "        " +
         kDomains + "\n" + rules +
         "      </allow_rule>\n"
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
}

}  // namespace saycan::service
