#include "sim/kinematic_chain.hpp"

#include "sim/error.hpp"

#include <algorithm>
#include <string>

namespace saycan::sim {
namespace {

// Eigen does not check indices in a release build: a short vector would be read past its end.
void require_size(const Eigen::VectorXd& q, Eigen::Index size, const char* what) {
  if (q.size() != size) {
    throw SimError(std::string(what) + " needs a vector of " + std::to_string(size) + " joint values, got " +
                   std::to_string(q.size()));
  }
}

}  // namespace

KinematicChain::KinematicChain(std::shared_ptr<const RobotModel> model, std::string_view base_link,
                               std::string_view tip_link)
    : model_(std::move(model)) {
  base_ = model_->link_index(base_link);
  tip_ = model_->link_index(tip_link);
  if (!model_->is_ancestor(base_, tip_)) {
    throw SimError("link '" + std::string(tip_link) + "' does not descend from '" + std::string(base_link) +
                   "', so they do not bound a chain");
  }
  for (int l = tip_; l != base_;) {
    const int j = model_->links()[l].parent_joint;
    path_.push_back(j);
    l = model_->joints()[j].parent_link;
  }
  std::reverse(path_.begin(), path_.end());
  for (int j : path_) {
    const Joint& joint = model_->joints()[j];
    if (joint.mimic_of >= 0)
      throw SimError("joint '" + joint.name + "' on the chain is a mimic joint, which a chain cannot drive");
    if (joint.moves()) moving_.push_back(j);
  }
  lower_.resize(dof());
  upper_.resize(dof());
  max_velocity_.resize(dof());
  for (int i = 0; i < dof(); ++i) {
    const Joint& joint = model_->joints()[moving_[i]];
    lower_[i] = joint.lower;
    upper_[i] = joint.upper;
    max_velocity_[i] = joint.max_velocity;
  }
}

Eigen::VectorXd KinematicChain::extract(const Eigen::VectorXd& model_q) const {
  require_size(model_q, model_->variable_count(), "KinematicChain::extract");
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = model_q[model_->joints()[moving_[i]].variable];
  return q;
}

void KinematicChain::insert(const Eigen::VectorXd& chain_q, Eigen::VectorXd& model_q) const {
  require_size(chain_q, dof(), "KinematicChain::insert");
  require_size(model_q, model_->variable_count(), "KinematicChain::insert");
  for (int i = 0; i < dof(); ++i) model_q[model_->joints()[moving_[i]].variable] = chain_q[i];
}

Eigen::Isometry3d KinematicChain::tip_pose(const Eigen::VectorXd& q) const {
  require_size(q, dof(), "KinematicChain::tip_pose");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int i = 0;
  for (int j : path_) {
    const bool moving = model_->joints()[j].moves();
    pose = pose * model_->joint_transform(j, moving ? q[i] : 0.0);
    if (moving) ++i;
  }
  return pose;
}

void KinematicChain::tip_pose_and_jacobian(const Eigen::VectorXd& q, Eigen::Isometry3d& pose,
                                           Jacobian& jacobian) const {
  require_size(q, dof(), "KinematicChain::tip_pose_and_jacobian");
  // Forward pass keeps each moving joint's axis and origin in the base frame; a second pass
  // needs the tip position, known only at the end.
  Eigen::Matrix<double, 3, Eigen::Dynamic> axes(3, dof()), origins(3, dof());
  pose = Eigen::Isometry3d::Identity();
  int i = 0;
  for (int j : path_) {
    const Joint& joint = model_->joints()[j];
    if (!joint.moves()) {
      pose = pose * joint.origin;
      continue;
    }
    const Eigen::Isometry3d at_joint = pose * joint.origin;  // the joint frame before it moves
    axes.col(i) = at_joint.linear() * joint.axis;
    origins.col(i) = at_joint.translation();
    pose = pose * model_->joint_transform(j, q[i]);
    ++i;
  }
  jacobian.resize(6, dof());
  const Eigen::Vector3d tip = pose.translation();
  for (int k = 0; k < dof(); ++k) {
    if (model_->joints()[moving_[k]].type == JointType::Prismatic) {
      jacobian.col(k) << axes.col(k), Eigen::Vector3d::Zero();
    } else {
      jacobian.col(k) << axes.col(k).cross(tip - origins.col(k)), axes.col(k);
    }
  }
}

}  // namespace saycan::sim
