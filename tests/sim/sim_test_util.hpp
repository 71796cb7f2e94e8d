// Helpers shared by the tests of the simulation layer's robot model, kinematics and collision.
#pragma once

#include "sim/kinematic_chain.hpp"
#include "sim/robot_model.hpp"
#include "sim/self_collision_matrix.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace saycan::sim::test {

inline const char* shipped_urdf() { return SAYCAN_MODELS_DIR "/robot/saycan_robot.urdf"; }

// Loading and the self-collision sampling are the slow parts; every test reads the same ones.
inline std::shared_ptr<const RobotModel> shipped_robot() {
  static const auto model = std::make_shared<const RobotModel>(RobotModel::from_urdf_file(shipped_urdf()));
  return model;
}

inline std::shared_ptr<const SelfCollisionMatrix> shipped_matrix() {
  static const auto matrix = std::make_shared<const SelfCollisionMatrix>(SelfCollisionMatrix::compute(*shipped_robot()));
  return matrix;
}

inline const KinematicChain& shipped_arm() {
  static const KinematicChain arm(shipped_robot(), "arm_base_link", "tool_frame");
  return arm;
}

// The model orders its variables by joint name, not along the arm, so tests set them by name.
inline void set_joint(const RobotModel& model, Eigen::VectorXd& q, const std::string& joint, double value) {
  const int variable = model.joints()[model.joint_index(joint)].variable;
  ASSERT_GE(variable, 0) << joint << " is not an independent joint";
  q[variable] = value;
}

// The full model vector for 7 arm values (base to tip) and the finger opening.
inline Eigen::VectorXd arm_state(std::initializer_list<double> arm, double fingers = 0.0) {
  const auto& chain = shipped_arm();
  Eigen::VectorXd q = chain.model().neutral_positions();
  Eigen::VectorXd a(static_cast<Eigen::Index>(arm.size()));
  Eigen::Index i = 0;
  for (double v : arm) a[i++] = v;
  chain.insert(a, q);
  q[chain.model().joints()[chain.model().joint_index("left_finger_joint")].variable] = fingers;
  return q;
}

// A fresh folder per test, removed afterwards; the mesh cache is keyed by path, so no two
// tests may write different files under the same name.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("saycan_sim_test_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  std::filesystem::path write(const std::filesystem::path& relative, const std::string& content) const {
    const auto file = path_ / relative;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace saycan::sim::test
