// The SRDF reader: MoveIt's elements read, the others skipped, what it writes read back the
// same, and every malformed, oversized or deeply nested file refused with a SimError at once.
#include "sim/srdf.hpp"
#include "sim/error.hpp"
#include "support/fifo.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

using namespace saycan::sim;
using saycan::test::Fifo;
using saycan::test::TempDir;

namespace {

const char* const kMoveItStyle = R"(<?xml version="1.0" encoding="UTF-8"?>
<!--This does not replace URDF, and is not an extension of URDF.-->
<robot name="panda">
  <group name="panda_arm">
    <chain base_link="panda_link0" tip_link="panda_link8"/>
  </group>
  <group name="hand">
    <link name="panda_hand"/>
    <joint name="panda_finger_joint1"/>
  </group>
  <group_state name="ready" group="panda_arm">
    <joint name="panda_joint1" value="0"/>
    <joint name="panda_joint2" value="-0.785"/>
  </group_state>
  <group_state name="open" group="hand">
    <joint name="panda_finger_joint1" value="0.035"/>
  </group_state>
  <end_effector name="hand" parent_link="panda_link8" group="hand" parent_group="panda_arm"/>
  <virtual_joint name="virtual_joint" type="floating" parent_frame="world" child_link="panda_link0"/>
  <passive_joint name="panda_finger_joint2"/>
  <disable_collisions link1="panda_link0" link2="panda_link1" reason="Adjacent"/>
  <disable_collisions link1="panda_link0" link2="panda_link3" reason="Never"/>
  <disable_collisions link1="panda_hand" link2="panda_leftfinger" reason="Default"/>
</robot>
)";

std::string refusal(const std::string& xml) {
  try {
    Srdf::parse(xml);
  } catch (const SimError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << xml.substr(0, 200);
  return "";
}

TEST(Srdf, ReadsWhatMoveItWritesAndSkipsTheRest) {
  const Srdf srdf = Srdf::parse(kMoveItStyle);
  EXPECT_EQ(srdf.robot_name, "panda");
  EXPECT_EQ(srdf.digest, "");
  ASSERT_EQ(srdf.chains.size(), 1u);
  EXPECT_EQ(srdf.chains[0].group, "panda_arm");
  EXPECT_EQ(srdf.chains[0].base_link, "panda_link0");
  EXPECT_EQ(srdf.chains[0].tip_link, "panda_link8");
  ASSERT_EQ(srdf.states.size(), 2u);
  EXPECT_EQ(srdf.states[0].name, "ready");
  EXPECT_EQ(srdf.states[0].group, "panda_arm");
  ASSERT_EQ(srdf.states[0].joints.size(), 2u);
  EXPECT_EQ(srdf.states[0].joints[1].joint, "panda_joint2");
  EXPECT_EQ(srdf.states[0].joints[1].values, std::vector<double>{-0.785});
  ASSERT_EQ(srdf.disabled.size(), 3u);
  EXPECT_EQ(srdf.disabled[2].link1, "panda_hand");
  EXPECT_EQ(srdf.disabled[2].link2, "panda_leftfinger");
  EXPECT_EQ(srdf.disabled[2].reason, "Default");
}

TEST(Srdf, WhatItWritesReadsBackTheSame) {
  Srdf srdf = Srdf::parse(kMoveItStyle);
  srdf.digest = "0123456789abcdef";
  srdf.robot_name = "a \"quoted\" <robot> & co";
  srdf.states[0].joints[0].values = {0.1 + 0.2, -1e-300, 3.141592653589793};
  const Srdf again = Srdf::parse(srdf.to_xml());
  EXPECT_EQ(again.robot_name, srdf.robot_name);
  EXPECT_EQ(again.digest, srdf.digest);
  EXPECT_EQ(again.states[0].joints[0].values, srdf.states[0].joints[0].values);
  EXPECT_EQ(again.to_xml(), srdf.to_xml());
}

TEST(Srdf, RefusesWhatIsNotAnSrdf) {
  EXPECT_EQ(refusal(""), "not an SRDF: the document is empty");
  EXPECT_EQ(refusal("{\"robot\": 1}"), "not an SRDF: the document is not XML (it does not begin with '<')");
  EXPECT_EQ(refusal("<robot name=\"r\">\n<group_state"), "not an SRDF: line 2: Failed to read Element name");
  EXPECT_EQ(refusal("<urdf name=\"r\"/>"), "not an SRDF: the root element is <urdf>, not <robot>");
  EXPECT_EQ(refusal("<robot/>"), "line 1: <robot> has no name attribute");
  EXPECT_EQ(refusal("<robot name=\"r\">\n<disable_collisions link1=\"a\"/></robot>"),
            "line 2: <disable_collisions> has no link2 attribute");
  EXPECT_EQ(refusal("<robot name=\"r\"><group_state name=\"s\" group=\"g\"><joint name=\"j\" value=\"nan\"/>"
                    "</group_state></robot>"),
            "line 1: value 'nan' is not a list of finite numbers");
  EXPECT_EQ(refusal("<robot name=\"r\"><group_state name=\"s\" group=\"g\"><joint name=\"j\" value=\"1e999\"/>"
                    "</group_state></robot>"),
            "line 1: value '1e999' is not a list of finite numbers");
  EXPECT_EQ(refusal("<robot name=\"r\"><group_state name=\"s\" group=\"g\"><joint name=\"j\" value=\"1x\"/>"
                    "</group_state></robot>"),
            "line 1: value '1x' is not a list of finite numbers");
  EXPECT_EQ(refusal("<robot name=\"r\"><saycan digest=\"ABC\"/></robot>"),
            "line 1: digest 'ABC' is not 16 lowercase hex digits");
  EXPECT_EQ(refusal(std::string("<robot name=\"r\">\0</robot>", 20)), "not an SRDF: it holds a NUL byte");
}

// TinyXML steps over a multi-byte character by the length its lead byte claims: an invalid one
// near the end made it read past the text (found by the SRDF's fuzz target, whose input is
// kept as a seed). Such text is refused before TinyXML sees it.
TEST(Srdf, RefusesTextThatIsNotUtf8) {
  EXPECT_EQ(refusal("<robot name=\"r\"><disable_collisions \xFB\xFB"), "not an SRDF: byte 36 is not valid UTF-8");
  EXPECT_EQ(refusal("<robot name=\"caf\xC3\"/>"), "not an SRDF: byte 16 is not valid UTF-8");
  EXPECT_EQ(Srdf::parse("<robot name=\"caf\xC3\xA9\"/>").robot_name, "caf\xC3\xA9");
}

TEST(Srdf, RefusesDeepNestingBeforeParsing) {
  std::string deep = "<robot name=\"r\">";
  for (int i = 0; i < 50000; ++i) deep += "<a>";
  const auto began = std::chrono::steady_clock::now();
  EXPECT_EQ(refusal(deep), "not an SRDF: elements nested more than 16 deep (the limit for an SRDF)");
  EXPECT_LT(std::chrono::steady_clock::now() - began, std::chrono::seconds(2));
}

TEST(Srdf, RefusesTooManyElements) {
  std::string many = "<robot name=\"r\">";
  for (std::size_t i = 0; i <= kMaxSrdfElements; ++i) many += "<a/>";
  many += "</robot>";
  ASSERT_LT(many.size(), kMaxSrdfBytes);
  EXPECT_EQ(refusal(many), "not an SRDF: more than 100000 elements (the limit for an SRDF)");
}

TEST(Srdf, ReadsOnlyARegularFileWithinItsCap) {
  TempDir dir;
  const auto big = dir.write("big.srdf", "<robot name=\"r\">" + std::string(kMaxSrdfBytes, ' ') + "</robot>");
  try {
    Srdf::load(big);
    ADD_FAILURE() << "an oversized SRDF loaded";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("the limit for an SRDF file"), std::string::npos) << e.what();
  }
  const Fifo fifo(dir / "fifo.srdf");
  const auto began = std::chrono::steady_clock::now();
  EXPECT_THROW(Srdf::load(dir / "fifo.srdf"), SimError);
  EXPECT_LT(std::chrono::steady_clock::now() - began, std::chrono::seconds(2));
  EXPECT_THROW(Srdf::load(dir.path()), SimError);
  try {
    Srdf::load(dir.write("broken.srdf", "<robot name=\"r\"><"));
    ADD_FAILURE() << "a broken SRDF loaded";
  } catch (const SimError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "broken.srdf").string() + ": not an SRDF", 0), 0u) << e.what();
  }
}

}  // namespace
