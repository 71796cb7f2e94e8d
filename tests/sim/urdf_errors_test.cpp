// Broken robot descriptions: each must be a SimError that says what is wrong and where, never a
// crash, a hang, another exception type or a model with geometry quietly missing.
#include "sim/error.hpp"
#include "sim/robot_model.hpp"
#include "sim_test_util.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace saycan::sim;
using saycan::test::TempDir;

namespace {

// The SimError's message, or a failure when there is none.
std::string load_error(const std::string& xml, const std::filesystem::path& base_dir = "") {
  try {
    RobotModel::from_urdf_string(xml, base_dir);
  } catch (const SimError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a SimError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "loaded without error:\n" << xml;
  return "";
}

std::string file_error(const std::filesystem::path& path) {
  try {
    RobotModel::from_urdf_file(path);
  } catch (const SimError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a SimError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "loaded without error: " << path;
  return "";
}

#define EXPECT_MENTIONS(message, text) \
  EXPECT_NE((message).find(text), std::string::npos) << "message: " << (message) << "\nshould mention: " << (text)

std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& extra = "") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/>" + extra + "</joint>";
}

const std::string kLimit = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";

std::string robot(const std::string& body) { return "<robot name=\"broken\">" + body + "</robot>"; }

TEST(UrdfErrors, TextThatIsNotXml) {
  const std::string m = load_error("this is not xml at all { }");
  EXPECT_MENTIONS(m, "not a valid URDF");
  EXPECT_MENTIONS(m, "not XML");
  EXPECT_MENTIONS(load_error(""), "empty");
  EXPECT_MENTIONS(load_error("<robot name=\"x\"><link name=\"a\">"), "not a valid URDF");  // cut short
  EXPECT_MENTIONS(load_error("<html><body/></html>"), "robot");
  // Refused before TinyXML, whose UTF-8 mode reads past an invalid lead byte near the end.
  EXPECT_MENTIONS(load_error("<?xml version=\"1.0\" encoding=\"UTF-8\"?><robot name=\"x\"><link \xFB"),
                  "byte 60 is not valid UTF-8");
}

TEST(UrdfErrors, AJointNamingALinkThatDoesNotExist) {
  const std::string m =
      load_error(robot(R"(<link name="a"/><link name="b"/>)" + joint("j", "fixed", "ghost_link", "b")));
  EXPECT_MENTIONS(m, "ghost_link");
  EXPECT_MENTIONS(m, "not found");
  const std::string c = load_error(robot(R"(<link name="a"/>)" + joint("j", "fixed", "a", "phantom_child")));
  EXPECT_MENTIONS(c, "phantom_child");
}

TEST(UrdfErrors, AJointCycleWithoutARoot) {
  const std::string m = load_error(robot(R"(<link name="a"/><link name="b"/>)" + joint("a_to_b", "fixed", "a", "b") +
                                         joint("b_to_a", "fixed", "b", "a")));
  EXPECT_MENTIONS(m, "root");
}

TEST(UrdfErrors, AJointCycleUnderARoot) {
  // urdfdom accepts this one (the root exists, link a merely has two parents); walking it
  // used to loop for ever.
  const std::string m = load_error(
      robot(R"(<link name="root"/><link name="a"/><link name="b"/>)" + joint("root_to_a", "fixed", "root", "a") +
            joint("a_to_b", "revolute", "a", "b", kLimit) + joint("b_to_a", "fixed", "b", "a")));
  EXPECT_MENTIONS(m, "link 'a'");
  EXPECT_MENTIONS(m, "root_to_a");
  EXPECT_MENTIONS(m, "b_to_a");
}

TEST(UrdfErrors, AJointFromALinkToItself) {
  const std::string m = load_error(robot(R"(<link name="root"/><link name="a"/>)" +
                                         joint("root_to_a", "fixed", "root", "a") + joint("loop", "fixed", "a", "a")));
  EXPECT_MENTIONS(m, "'a'");
}

TEST(UrdfErrors, JointsThisLoaderCannotUse) {
  EXPECT_MENTIONS(load_error(robot(R"(<link name="a"/><link name="b"/>)" + joint("hover", "floating", "a", "b"))),
                  "hover");
  EXPECT_MENTIONS(load_error(robot(R"(<link name="a"/><link name="b"/>)" + joint("j", "wobbly", "a", "b"))), "wobbly");
  EXPECT_MENTIONS(load_error(robot(R"(<link name="a"/><link name="b"/>)" + joint("j", "revolute", "a", "b"))),
                  "limits");
  EXPECT_MENTIONS(load_error(robot(R"(<link name="a"/><link name="b"/>)" +
                                   joint("twist", "revolute", "a", "b", R"(<axis xyz="0 0 0"/>)" + kLimit))),
                  "zero axis");
  EXPECT_MENTIONS(
      load_error(robot(R"(<link name="a"/><link name="b"/>)" +
                       joint("j", "revolute", "a", "b", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)"))),
      "lower limit above upper");
  EXPECT_MENTIONS(load_error(robot(R"(<link name="a"/><link name="b"/>)" +
                                   joint("copycat", "revolute", "a", "b", kLimit + R"(<mimic joint="nobody"/>)"))),
                  "nobody");
}

TEST(UrdfErrors, BadPrimitiveGeometryNamesTheLink) {
  const std::string m = load_error(
      robot(R"(<link name="crate"><collision><geometry><box size="0.1 -0.2 0.3"/></geometry></collision></link>)"));
  EXPECT_MENTIONS(m, "crate");
  EXPECT_MENTIONS(m, "box");
}

TEST(UrdfErrors, AMalformedCollisionIsNotSilentlyDropped) {
  // urdfdom logs these and hands back the link without the collision: a robot that would
  // pass through whatever that geometry was meant to keep it out of.
  const std::string scale = load_error(robot(
      R"(<link name="hull"><collision><geometry><mesh filename="x.stl" scale="a b c"/></geometry></collision></link>)"));
  EXPECT_MENTIONS(scale, "hull");
  EXPECT_MENTIONS(scale, "scale");
  const std::string empty = load_error(robot(R"(<link name="shell"><collision><geometry/></collision></link>)"));
  EXPECT_MENTIONS(empty, "shell");
  // A broken visual stops urdfdom before it reads the collisions that follow it.
  const std::string visual =
      load_error(robot(R"(<link name="arm"><visual><geometry><cylinder radius="x" length="1"/></geometry></visual>)"
                       R"(<collision><geometry><box size="1 1 1"/></geometry></collision></link>)"));
  EXPECT_MENTIONS(visual, "arm");
}

TEST(UrdfErrors, AMissingMeshFileNamesTheFileAndTheLink) {
  TempDir dir;
  const auto urdf =
      dir.write("robot.urdf", robot(R"(<link name="gripper_shell"><collision><geometry>)"
                                    R"(<mesh filename="meshes/absent_shell.stl"/></geometry></collision></link>)"));
  const std::string m = file_error(urdf);
  EXPECT_MENTIONS(m, "absent_shell.stl");
  EXPECT_MENTIONS(m, "gripper_shell");
  EXPECT_MENTIONS(m, urdf.string());
  // The same through a package that cannot be found: the URI is what to fix.
  const std::string p = load_error(
      robot(R"(<link name="cover"><collision><geometry>)"
            R"(<mesh filename="package://no_such_package_here/meshes/c.dae"/></geometry></collision></link>)"),
      dir.path());
  EXPECT_MENTIONS(p, "package://no_such_package_here/meshes/c.dae");
  EXPECT_MENTIONS(p, "cover");
}

TEST(UrdfErrors, AnUnreadableMeshFileNamesTheFileAndTheLink) {
  TempDir dir;
  std::mt19937 rng(42);
  std::string noise(3000, '\0');
  for (auto& c : noise) c = static_cast<char>(rng());
  dir.write("meshes/noise.stl", noise);
  dir.write("meshes/words.stl", "this is a text file that only claims to be a mesh\n");
  dir.write("meshes/empty.obj", "");
  for (const char* name : {"noise.stl", "words.stl", "empty.obj"}) {
    const auto urdf = dir.write(std::string("robot_") + name + ".urdf",
                                robot(R"(<link name="panel"><collision><geometry><mesh filename="meshes/)" +
                                      std::string(name) + R"("/></geometry></collision></link>)"));
    const std::string m = file_error(urdf);
    EXPECT_MENTIONS(m, name);
    EXPECT_MENTIONS(m, "panel");
  }
}

TEST(UrdfErrors, AMeshOfNonFiniteVerticesIsRefused) {
  // A well-formed binary STL whose one triangle is NaN: assimp reads it happily.
  TempDir dir;
  std::string stl(80, '\0');
  const std::uint32_t count = 1;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 12; ++i) stl.append(reinterpret_cast<const char*>(&nan), 4);
  stl.append(2, '\0');
  dir.write("nan.stl", stl);
  const auto urdf = dir.write(
      "robot.urdf",
      robot(R"(<link name="ghost"><collision><geometry><mesh filename="nan.stl"/></geometry></collision></link>)"));
  const std::string m = file_error(urdf);
  EXPECT_MENTIONS(m, "nan.stl");
  EXPECT_MENTIONS(m, "finite");
}

TEST(UrdfErrors, AUrdfFileThatDoesNotExist) {
  const std::string m = file_error("/nonexistent/folder/robot_that_is_not_there.urdf");
  EXPECT_MENTIONS(m, "/nonexistent/folder/robot_that_is_not_there.urdf");
  EXPECT_MENTIONS(m, "cannot be opened");
}

TEST(UrdfErrors, AUrdfPathThatIsAFolder) {
  TempDir dir;
  const std::string m = file_error(dir.path());
  EXPECT_MENTIONS(m, dir.path().string());
  EXPECT_MENTIONS(m, "directory");
}

TEST(UrdfErrors, AFileErrorNamesTheFile) {
  TempDir dir;
  const auto urdf = dir.write("garbage.urdf", "\x01\x02 binary junk");
  const std::string m = file_error(urdf);
  EXPECT_MENTIONS(m, urdf.string());
  EXPECT_MENTIONS(m, "not a valid URDF");
}

TEST(UrdfErrors, AFailedParseLeavesLoggingAsItWas) {
  // The capture of urdfdom's messages is undone even after failures: the next good load works
  // and a failing one still reports its own message, not the previous one's.
  EXPECT_MENTIONS(load_error(robot(R"(<link name="a"/><link name="b"/>)" + joint("j", "fixed", "first_ghost", "b"))),
                  "first_ghost");
  const std::string second =
      load_error(robot(R"(<link name="a"/><link name="b"/>)" + joint("j", "fixed", "second_ghost", "b")));
  EXPECT_MENTIONS(second, "second_ghost");
  EXPECT_EQ(second.find("first_ghost"), std::string::npos) << second;
  EXPECT_NO_THROW(RobotModel::from_urdf_string(robot(R"(<link name="a"/>)"), ""));
}

}  // namespace

// urdfdom itself leaks the links of a joint loop that it refuses (it drops its model while
// the links still own each other); that is its memory, not ours, and LeakSanitizer in the
// asan preset would fail the cycle test on it.
extern "C" const char* __lsan_default_suppressions() { return "leak:liburdfdom_model.so\n"; }
