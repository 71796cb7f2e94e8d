// A URDF is read within limits: elements nested past the limit are refused before TinyXML
// recurses into them (50,000 deep overflowed its stack), and a profile whose URDF is a device
// that never ends is refused instead of read for ever.
#include "sim/error.hpp"
#include "sim/robot.hpp"
#include "sim/robot_model.hpp"
#include "sim/xml_depth.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace saycan::sim;
using saycan::test::TempDir;

namespace {

std::string nested(std::size_t depth) {
  std::string xml = "<robot name=\"deep\">";
  for (std::size_t i = 1; i < depth; ++i) xml += "<link name=\"l\">";
  for (std::size_t i = 1; i < depth; ++i) xml += "</link>";
  return xml + "</robot>";
}

TEST(UrdfLimits, ElementsNested50000DeepAreRefusedNamingTheLimit) {
  try {
    RobotModel::from_urdf_string(nested(50000), "");
    ADD_FAILURE() << "loaded";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("nested more than 64 deep (the limit for URDF)"), std::string::npos)
        << e.what();
  }
}

TEST(UrdfLimits, AProfileWhoseUrdfIsDevZeroIsRefused) {
  std::ifstream in(SAYCAN_MODELS_DIR "/robot/saycan_robot.json");
  nlohmann::json profile = nlohmann::json::parse(in);
  profile["urdf"] = "/dev/zero";
  TempDir dir;
  try {
    Robot::load(dir.write("robot.json", profile.dump()));
    ADD_FAILURE() << "loaded";
  } catch (const SimError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/dev/zero"), std::string::npos) << what;
    EXPECT_NE(what.find("a character device, not a regular file"), std::string::npos) << what;
  }
}

TEST(XmlDepth, CountsElementsNotTheirLookalikes) {
  EXPECT_EQ(xml_nesting_depth("<a><b/><c><d></d></c></a>", 64), 3u);
  EXPECT_EQ(xml_nesting_depth("<?xml version=\"1.0\"?><!DOCTYPE a><a><!-- <b><c><d> --></a>", 64), 1u);
  EXPECT_EQ(xml_nesting_depth("<a><![CDATA[<b><c>]]><x k='>' v=\"/>\"><y/></x></a>", 64), 3u);
}

TEST(XmlDepth, StopsJustPastTheLimit) {
  EXPECT_EQ(xml_nesting_depth(nested(64), 64), 64u);
  EXPECT_EQ(xml_nesting_depth(nested(65), 64), 65u);
  EXPECT_EQ(xml_nesting_depth(nested(100000), 64), 65u);
}

}  // namespace
