// Mesh collision geometry as a third-party URDF would give it: STL and OBJ files found by a
// relative path or a package:// URI, scaled per axis, and colliding where the scaled surface is.
#include "sim/arm_planner.hpp"
#include "sim/collision_world.hpp"
#include "sim/error.hpp"
#include "sim/robot_model.hpp"
#include "sim/shape.hpp"
#include "sim_test_util.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

using namespace saycan::sim;
using saycan::test::ScopedEnv;
using saycan::test::TempDir;

namespace {

// A unit cube about the origin: 8 corners, 6 faces.
const double kCorners[8][3] = {{-0.5, -0.5, -0.5}, {0.5, -0.5, -0.5}, {0.5, 0.5, -0.5}, {-0.5, 0.5, -0.5},
                               {-0.5, -0.5, 0.5},  {0.5, -0.5, 0.5},  {0.5, 0.5, 0.5},  {-0.5, 0.5, 0.5}};
const int kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

std::string ascii_stl_cube() {
  std::ostringstream out;
  out << "solid cube\n";
  for (const auto& q : kQuads) {
    const int triangles[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
    for (const auto& t : triangles) {
      out << "  facet normal 0 0 0\n    outer loop\n";
      for (int k = 0; k < 3; ++k) {
        const auto& c = kCorners[t[k]];
        out << "      vertex " << c[0] << " " << c[1] << " " << c[2] << "\n";
      }
      out << "    endloop\n  endfacet\n";
    }
  }
  out << "endsolid cube\n";
  return out.str();
}

std::string obj_cube() {
  std::ostringstream out;
  out << "# unit cube\n";
  for (const auto& c : kCorners) out << "v " << c[0] << " " << c[1] << " " << c[2] << "\n";
  for (const auto& q : kQuads) out << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
  return out.str();
}

std::string one_mesh_robot(const std::string& filename, const std::string& scale_attribute) {
  return R"(<?xml version="1.0"?>
<robot name="mesh_bot">
  <link name="base"/>
  <joint name="mount" type="fixed">
    <parent link="base"/><child link="body"/>
    <origin xyz="0 0 1"/>
  </joint>
  <link name="body">
    <visual><geometry><mesh filename=")" +
         filename + "\"" + scale_attribute + R"(/></geometry></visual>
    <collision name="hull"><geometry><mesh filename=")" +
         filename + "\"" + scale_attribute + R"(/></geometry></collision>
  </link>
</robot>)";
}

// The scale under test: the cube becomes 0.2 x 0.1 x 0.4 about (0, 0, 1).
const char* const kScale = R"( scale="0.2 0.1 0.4")";
const Eigen::Vector3d kHalf(0.1, 0.05, 0.2);

// A small sphere straddling the scaled surface on each axis must touch it; the same sphere
// a centimetre beyond it must not, which it would if the scale were ignored or swapped.
void expect_collides_as_scaled_box(const std::shared_ptr<const RobotModel>& model) {
  const auto& body = model->links()[model->link_index("body")];
  ASSERT_EQ(body.collisions.size(), 1u);
  EXPECT_EQ(body.collisions[0].shape.kind, Shape::Kind::Mesh);
  EXPECT_TRUE(body.collisions[0].shape.dimensions.isApprox(Eigen::Vector3d(0.2, 0.1, 0.4)));
  EXPECT_NEAR(body.collisions[0].shape.bounding_radius, kHalf.norm(), 1e-9);

  auto matrix = std::make_shared<SelfCollisionMatrix>(SelfCollisionMatrix::compute(*model, 10));
  CollisionWorld world(model, matrix);
  RobotState state;
  state.q = model->neutral_positions();
  const double r = 0.01;
  world.add_obstacle("probe", {PlacedShape{Shape::sphere(r), Eigen::Isometry3d::Identity()}},
                     Eigen::Isometry3d::Identity());
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      SCOPED_TRACE(testing::Message() << "axis " << axis << " side " << side);
      Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
      p.translation() = Eigen::Vector3d(0, 0, 1);
      p.translation()[axis] += side * (kHalf[axis] - 0.5 * r);
      world.set_obstacle_pose("probe", p);
      const CollisionReport inside = world.check(state);
      EXPECT_TRUE(inside.collision);
      EXPECT_TRUE((inside.first == "link body" && inside.second == "probe") ||
                  (inside.first == "probe" && inside.second == "link body"));
      p.translation()[axis] += side * (r + 0.01 + 0.5 * r);
      world.set_obstacle_pose("probe", p);
      EXPECT_FALSE(world.in_collision(state));
      EXPECT_NEAR(world.min_distance(state).distance, 0.01, 1e-3);
    }
  }
}

TEST(Mesh, AsciiStlByRelativePathWithScale) {
  TempDir dir;
  dir.write("meshes/cube.stl", ascii_stl_cube());
  const auto urdf = dir.write("robot.urdf", one_mesh_robot("meshes/cube.stl", kScale));
  const auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(urdf));
  EXPECT_EQ(std::filesystem::path(model->links()[model->link_index("body")].collisions[0].shape.mesh_file),
            dir.path() / "meshes/cube.stl");
  expect_collides_as_scaled_box(model);
}

TEST(Mesh, ObjByPackageUriBesideThePackagesUrdfFolder) {
  // The usual layout of a ROS description package: <package>/urdf and <package>/meshes.
  TempDir dir;
  dir.write("my_robot_description/meshes/cube.obj", obj_cube());
  const auto urdf = dir.write("my_robot_description/urdf/robot.urdf",
                              one_mesh_robot("package://my_robot_description/meshes/cube.obj", kScale));
  const auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(urdf));
  EXPECT_EQ(std::filesystem::path(model->links()[model->link_index("body")].collisions[0].shape.mesh_file),
            dir.path() / "my_robot_description/meshes/cube.obj");
  expect_collides_as_scaled_box(model);
}

TEST(Mesh, StlByPackageUriFoundThroughRosPackagePath) {
  TempDir dir;
  dir.write("workspace/src/other_thing/.keep", "");
  dir.write("workspace/src/cube_description/meshes/cube.stl", ascii_stl_cube());
  // The URDF lives elsewhere, so only ROS_PACKAGE_PATH can lead to the package.
  const auto urdf =
      dir.write("elsewhere/robot.urdf", one_mesh_robot("package://cube_description/meshes/cube.stl", kScale));
  ScopedEnv env("ROS_PACKAGE_PATH",
                (dir.path() / "nothing_here").string() + ":" + (dir.path() / "workspace/src").string());
  const auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(urdf));
  EXPECT_EQ(std::filesystem::path(model->links()[model->link_index("body")].collisions[0].shape.mesh_file),
            dir.path() / "workspace/src/cube_description/meshes/cube.stl");
  expect_collides_as_scaled_box(model);
}

TEST(Mesh, PackageUriFromAUrdfStringWithoutAFolderDoesNotThrowAFilesystemError) {
  // No base folder: a package that cannot be found is a SimError naming the URI, not a
  // std::filesystem_error from making "" absolute.
  try {
    RobotModel::from_urdf_string(one_mesh_robot("package://surely_absent_pkg/meshes/cube.stl", ""), "");
    FAIL() << "expected SimError";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("package://surely_absent_pkg/meshes/cube.stl"), std::string::npos) << e.what();
  }
}

TEST(Mesh, FileUriAndAbsolutePath) {
  TempDir dir;
  const auto stl = dir.write("cube.stl", ascii_stl_cube());
  for (const std::string& name : {"file://" + stl.string(), stl.string()}) {
    const auto model = RobotModel::from_urdf_string(one_mesh_robot(name, R"( scale="2 2 2")"), "/nonexistent");
    const auto& shape = model.links()[model.link_index("body")].collisions[0].shape;
    EXPECT_EQ(shape.mesh_file, stl.string());
    EXPECT_NEAR(shape.bounding_radius, std::sqrt(3.0), 1e-9);
  }
}

TEST(Mesh, ShapeMeshReadsFilesDirectly) {
  TempDir dir;
  const auto obj = dir.write("cube.obj", obj_cube());
  const Shape s = Shape::mesh(obj.string(), {1, 1, 1});
  EXPECT_EQ(s.kind, Shape::Kind::Mesh);
  ASSERT_TRUE(s.geometry);
  EXPECT_NEAR(s.bounding_radius, 0.5 * std::sqrt(3.0), 1e-9);
  EXPECT_NE(s.describe().find(obj.string()), std::string::npos);
  // The same file at the same scale is built once and shared.
  EXPECT_EQ(Shape::mesh(obj.string(), {1, 1, 1}).geometry, s.geometry);
  EXPECT_NE(Shape::mesh(obj.string(), {2, 1, 1}).geometry, s.geometry);
  EXPECT_THROW(Shape::mesh(obj.string(), {1, 0, 1}), SimError);
}

// Whether a small sphere at `point` touches the robot at its neutral pose.
bool probe_hits(const std::shared_ptr<const RobotModel>& model, const Eigen::Vector3d& point, double radius = 0.01) {
  CollisionWorld world(model, std::make_shared<SelfCollisionMatrix>(SelfCollisionMatrix::compute(*model, 10)));
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = point;
  world.add_obstacle("probe", {PlacedShape{Shape::sphere(radius), Eigen::Isometry3d::Identity()}}, p);
  RobotState state;
  state.q = model->neutral_positions();
  return world.in_collision(state);
}

TEST(Mesh, ColladaZUpStaysZUpAndItsUnitApplies) {
  // A slab 1 x 1 x 2 m standing on its base, written in centimetres with Z up, as exporters
  // for ROS write them. Assimp by default turns it to Y up: lying along y.
  const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="slab">
      <mesh>
        <source id="slab-positions">
          <float_array id="slab-positions-array" count="24">-50 -50 0 50 -50 0 50 50 0 -50 50 0 -50 -50 200 50 -50 200 50 50 200 -50 50 200</float_array>
          <technique_common>
            <accessor source="#slab-positions-array" count="8" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="slab-vertices"><input semantic="POSITION" source="#slab-positions"/></vertices>
        <triangles count="12">
          <input semantic="VERTEX" source="#slab-vertices" offset="0"/>
          <p>0 2 1 0 3 2 4 5 6 4 6 7 0 1 5 0 5 4 2 3 7 2 7 6 1 2 6 1 6 5 0 4 7 0 7 3</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="slab-node"><instance_geometry url="#slab"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  TempDir dir;
  dir.write("meshes/slab.dae", dae);
  const auto urdf = dir.write("robot.urdf", one_mesh_robot("meshes/slab.dae", ""));
  const auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(urdf));
  // The mount lifts it by 1 m: it spans z 1 .. 3 and x, y -0.5 .. 0.5.
  EXPECT_NEAR(model->links()[model->link_index("body")].collisions[0].shape.bounding_radius, std::sqrt(0.5 + 4.0),
              1e-6);
  EXPECT_TRUE(probe_hits(model, {0.0, 0.0, 2.995}));   // its top face
  EXPECT_TRUE(probe_hits(model, {0.495, 0.0, 2.5}));   // a side face, high up
  EXPECT_FALSE(probe_hits(model, {0.0, 1.995, 1.0}));  // where a Y-up reading would put its top
}

TEST(Mesh, AMeshFileRewrittenInPlaceIsReadAgain) {
  TempDir dir;
  const auto stl = dir.write("cube.stl", ascii_stl_cube());
  const Shape before = Shape::mesh(stl.string(), {1, 1, 1});
  EXPECT_NEAR(before.bounding_radius, 0.5 * std::sqrt(3.0), 1e-9);
  // Twice the size, same name: a cached BVH would keep the old cube.
  std::ostringstream doubled;
  {
    std::istringstream in(ascii_stl_cube());
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::string first;
      words >> first;
      if (first == "vertex") {
        double x, y, z;
        words >> x >> y >> z;
        doubled << "      vertex " << 2 * x << " " << 2 * y << " " << 2 * z << "\n";
      } else {
        doubled << line << "\n";
      }
    }
  }
  dir.write("cube.stl", doubled.str());
  const Shape after = Shape::mesh(stl.string(), {1, 1, 1});
  EXPECT_NEAR(after.bounding_radius, std::sqrt(3.0), 1e-9);
  EXPECT_NE(after.geometry, before.geometry);
}

TEST(Shape, PrimitivesKeepTheirSizeAndRefuseNonsense) {
  EXPECT_NEAR(Shape::box({0.2, 0.4, 0.4}).bounding_radius, 0.3, 1e-12);
  EXPECT_NEAR(Shape::cylinder(0.3, 0.8).bounding_radius, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(Shape::sphere(0.25).bounding_radius, 0.25);
  EXPECT_EQ(Shape::box({1, 2, 3}).describe(), "box 1x2x3");
  EXPECT_THROW(Shape::box({1, -2, 3}), SimError);
  EXPECT_THROW(Shape::cylinder(0.1, 0.0), SimError);
  EXPECT_THROW(Shape::sphere(std::numeric_limits<double>::quiet_NaN()), SimError);
  EXPECT_THROW(Shape::sphere(std::numeric_limits<double>::infinity()), SimError);
}

}  // namespace

namespace {

// A third-party arm in its own package: every link a mesh, found by package:// URIs and
// scaled, a shoulder yaw and two pitch joints. It must load, and plan around an obstacle.
TEST(Mesh, AThirdPartyMeshArmLoadsAndPlansAroundAnObstacle) {
  TempDir dir;
  dir.write("acme_arm/meshes/link.stl", ascii_stl_cube());
  const auto urdf = dir.write("acme_arm/urdf/acme.urdf", R"(<?xml version="1.0"?>
<robot name="acme">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><mesh filename="package://acme_arm/meshes/link.stl" scale="0.2 0.2 0.1"/></geometry></collision></link>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="turret"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="turret"><collision><origin xyz="0 0 0.05"/><geometry><mesh filename="package://acme_arm/meshes/link.stl" scale="0.08 0.08 0.1"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="turret"/><child link="upper"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <link name="upper"><collision><origin xyz="0 0 0.2"/><geometry><mesh filename="package://acme_arm/meshes/link.stl" scale="0.05 0.05 0.36"/></geometry></collision></link>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>
  <link name="fore"><collision><origin xyz="0 0 0.15"/><geometry><mesh filename="package://acme_arm/meshes/link.stl" scale="0.04 0.04 0.26"/></geometry></collision></link>
  <joint name="tip_joint" type="fixed"><parent link="fore"/><child link="tip"/><origin xyz="0 0 0.3"/></joint>
  <link name="tip"/>
</robot>)");
  auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(urdf));
  ASSERT_EQ(model->variable_count(), 3);
  for (const auto& link : model->links()) {
    for (const auto& c : link.collisions) EXPECT_EQ(c.shape.kind, Shape::Kind::Mesh) << link.name;
  }
  const KinematicChain arm(model, "base", "tip");
  auto matrix = std::make_shared<const SelfCollisionMatrix>(SelfCollisionMatrix::compute(*model));
  CollisionWorld world(model, matrix);

  RobotState start{BasePose{}, model->neutral_positions()};
  Eigen::VectorXd from(3), to(3);
  from << -1.2, 0.9, 0.6;
  to << 1.2, 0.9, 0.6;
  arm.insert(from, start.q);
  // A post where the arm sweeps halfway, tall enough that only lifting the arm clears it.
  RobotState mid = start;
  arm.insert(Eigen::Vector3d(0.0, 0.9, 0.6), mid.q);
  world.pose(mid);
  const Eigen::Vector3d elbow = world.link_poses_world()[model->link_index("fore")].translation();
  world.add_obstacle("post",
                     {PlacedShape{Shape::box({0.1, 0.1, 2.0 * elbow.z() - 0.05}), Eigen::Isometry3d::Identity()}},
                     Eigen::Isometry3d(Eigen::Translation3d(elbow.x(), elbow.y(), 0.0)));
  ASSERT_TRUE(world.in_collision(mid));

  ArmPlanner planner(world, arm);
  const auto plan = planner.plan_to_joints(start, to, {});
  ASSERT_TRUE(plan.ok()) << plan.reason;
  EXPECT_GT(plan.waypoints.size(), 2u);
  RobotState probe = start;
  for (std::size_t i = 1; i < plan.waypoints.size(); ++i) {
    const auto& a = plan.waypoints[i - 1];
    const auto& b = plan.waypoints[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / 0.002)));
    for (int k = 0; k <= n; ++k) {
      arm.insert(a + (b - a) * (static_cast<double>(k) / n), probe.q);
      ASSERT_FALSE(world.in_collision(probe)) << "segment " << i << " step " << k;
    }
  }
}

}  // namespace
