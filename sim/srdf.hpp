// The parts of an SRDF (MoveIt's Semantic Robot Description Format) that saycan reads and
// writes: the pairs of links whose collisions are not checked, the groups given as a chain and
// the named states of a group. Any other element (end effectors, virtual joints, passive
// joints) is skipped, so that the SRDF of a MoveIt configuration package loads as it is. An
// SRDF made by `saycan robot-setup` also holds <saycan digest="..."/>, which MoveIt ignores.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace saycan::sim {

// An SRDF holds at most this many bytes and elements, nested at most this deep: a robot of 200
// links with every pair disabled is 20,000 elements and 2 MB, and MoveIt's SRDFs nest 3 deep.
// The element count bounds what TinyXML allocates, and the depth scan (xml_depth.hpp) keeps
// its recursive parser off the stack's end.
inline constexpr std::uint64_t kMaxSrdfBytes = std::uint64_t{4} << 20;
inline constexpr std::size_t kMaxSrdfElements = 100000;
inline constexpr std::size_t kMaxSrdfDepth = 16;

struct Srdf {
  struct DisabledPair {
    std::string link1, link2;
    std::string reason;  // "Adjacent", "Never", "Always", "Default", "User", ...
  };
  struct Chain {
    std::string group, base_link, tip_link;
  };
  struct GroupState {
    struct JointValue {
      std::string joint;
      std::vector<double> values;  // one for a revolute or prismatic joint
    };
    std::string name, group;
    std::vector<JointValue> joints;
  };

  std::string robot_name;
  // What <saycan digest="..."/> says the SRDF was made from (robot_digest.hpp); empty in an
  // SRDF that saycan did not write.
  std::string digest;
  std::vector<Chain> chains;
  std::vector<DisabledPair> disabled;
  std::vector<GroupState> states;

  // Both throw SimError saying what is wrong and where (the line, for a syntax error); load's
  // errors begin with the file.
  static Srdf parse(const std::string& xml);
  static Srdf load(const std::filesystem::path& file);

  std::string to_xml() const;
};

}  // namespace saycan::sim
