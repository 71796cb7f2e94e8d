#include "skills/execution.hpp"

#include "sim/motion_bound.hpp"

#include <cctype>
#include <cmath>

namespace saycan::skills {

bool Execution::step(const sim::MotionReport& report, const std::string& what) {
  if (report.ok) return true;
  fail(what + ": " + report.reason);
  return false;
}

bool Execution::navigate(const sim::BasePose& goal, const std::string& what) {
  const auto& here = kitchen_.sim().state().base;
  // Already there: a plan of no length is no motion, and the noise of a drive does not apply.
  if (std::hypot(goal.x - here.x, goal.y - here.y) < 1e-3 &&
      std::abs(sim::angle_difference(goal.theta, here.theta)) < 1e-3)
    return true;
  if (!step(kitchen_.sim().move_base(goal), what)) return false;
  kitchen_.perturb_base();
  return true;
}

bool Execution::tuck(const std::string& what) {
  // Something held hangs below the gripper: carried forward, it clears the robot's body.
  const auto& arm = *kitchen_.robot().arm;
  const Eigen::VectorXd& tucked = kitchen_.robot().arm_pose(kitchen_.sim().held() ? "carry" : "tucked");
  if ((arm.extract(kitchen_.sim().state().q) - tucked).cwiseAbs().maxCoeff() < 1e-6) return true;
  return step(kitchen_.sim().move_arm(tucked), what);
}

bool Execution::straight(const Eigen::Isometry3d& tool, const std::string& what) {
  return step(kitchen_.sim().move_arm_straight(tool), what);
}

bool Execution::reach(const Eigen::Isometry3d& tool, const std::string& what) {
  return step(kitchen_.sim().move_arm_to_pose(tool), what);
}

void Execution::recover() { tuck("cannot tuck the arm"); }

SkillOutcome Execution::fail(std::string reason) {
  if (ok_) {
    ok_ = false;
    reason_ = std::move(reason);
  }
  return outcome();
}

SkillOutcome Execution::refuse(std::string reason) {
  const bool before_any_motion = ok_ && kitchen_.sim().clock() == started_;
  fail(std::move(reason));
  refused_ = refused_ || before_any_motion;
  return outcome();
}

SkillOutcome Execution::outcome() const { return {ok_, reason_, kitchen_.sim().clock() - started_, refused_}; }

std::string with_article(const std::string& noun) {
  const bool vowel =
      !noun.empty() && std::string("aeiou").find(static_cast<char>(std::tolower(noun[0]))) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

}  // namespace saycan::skills
