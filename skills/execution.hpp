// The running of one skill: its motions in order, their simulated time added up, stopping
// at the first that fails with a reason that says which step it was.
#pragma once

#include "skills/skill.hpp"

#include <string>

namespace saycan::skills {

class Execution {
 public:
  explicit Execution(sim::Kitchen& kitchen) : kitchen_(kitchen), started_(kitchen.sim().clock()) {}

  sim::Kitchen& kitchen() { return kitchen_; }

  // Each returns false after recording the failure as "WHAT: the motion's reason".
  bool step(const sim::MotionReport& report, const std::string& what);
  bool navigate(const sim::BasePose& goal, const std::string& what);  // the noise model applies
  bool tuck(const std::string& what);  // arm tucked, or in its carry pose when it holds something
  bool straight(const Eigen::Isometry3d& tool, const std::string& what);
  bool reach(const Eigen::Isometry3d& tool, const std::string& what);

  // After a failure: tries to tuck the arm so that the next skill starts from a safe pose;
  // the failure it reports stays the first one.
  void recover();

  SkillOutcome fail(std::string reason);
  // A failure before any motion, for a precondition that the symbolic state alone decides
  // (what is held, where the robot or the object is, whether a drawer is open), so that the
  // same state would be refused again. Anything that depends on poses, IK or chance is a
  // fail(): it may go otherwise from the same symbolic state. After a motion it is a fail().
  SkillOutcome refuse(std::string reason);
  SkillOutcome outcome() const;

 private:
  sim::Kitchen& kitchen_;
  double started_;
  bool ok_ = true;
  bool refused_ = false;
  std::string reason_;
};

// "a coke can", "an apple": the article by spelling, as the skill texts use it.
std::string with_article(const std::string& noun);

}  // namespace saycan::skills
