// A serial chain of a robot model from a base link to a tip link, chosen by name: the arm.
// Its own joint vector holds the chain's moving joints in order from base to tip; the tip
// pose and the geometric Jacobian are expressed in the base link's frame.
#pragma once

#include "sim/robot_model.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string_view>
#include <vector>

namespace saycan::sim {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class KinematicChain {
 public:
  // Throws SimError when a link is unknown, the tip does not descend from the base, or a mimic
  // joint lies on the path.
  KinematicChain(std::shared_ptr<const RobotModel> model, std::string_view base_link, std::string_view tip_link);

  const RobotModel& model() const { return *model_; }
  std::shared_ptr<const RobotModel> model_ptr() const { return model_; }
  int base_link() const { return base_; }
  int tip_link() const { return tip_; }
  int dof() const { return static_cast<int>(moving_.size()); }
  // The model joint index of each chain variable, base to tip.
  const std::vector<int>& joints() const { return moving_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& max_velocity() const { return max_velocity_; }
  bool is_continuous(int i) const { return model_->joints()[moving_[i]].type == JointType::Continuous; }

  Eigen::VectorXd extract(const Eigen::VectorXd& model_q) const;
  void insert(const Eigen::VectorXd& chain_q, Eigen::VectorXd& model_q) const;

  Eigen::Isometry3d tip_pose(const Eigen::VectorXd& q) const;
  // Columns: [linear velocity; angular velocity] of the tip per unit joint speed.
  void tip_pose_and_jacobian(const Eigen::VectorXd& q, Eigen::Isometry3d& pose, Jacobian& jacobian) const;

 private:
  std::shared_ptr<const RobotModel> model_;
  int base_ = -1;
  int tip_ = -1;
  std::vector<int> path_;    // every joint from base to tip, fixed ones included
  std::vector<int> moving_;  // the moving ones among them
  Eigen::VectorXd lower_, upper_, max_velocity_;
};

}  // namespace saycan::sim
