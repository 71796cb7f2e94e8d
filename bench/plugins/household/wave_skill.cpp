#include "wave_skill.hpp"

#include "arm_swing.hpp"
#include "come_to_rest.hpp"
#include "sim/error.hpp"
#include "skills/execution.hpp"
#include "stance.hpp"

namespace saycan::household {
namespace {

// The upper arm upright and the forearm leaning a little towards the person, the hand high
// where they see it; the wrist waves it by 0.6 rad to either side.
const std::map<std::string, double> kRaised = {
    {"shoulder_lift_joint", 0.0}, {"elbow_joint", 0.6}, {"wrist_flex_joint", 0.0}};
const Swing kWave = {"wrist_flex_joint", 0.6, 2};

}  // namespace

WaveSkill::WaveSkill(const sim::Location& user)
    : Skill("wave to the " + user.name, {"wave", std::nullopt, skills::attributes_of(user)}), user_(user.name) {}

skills::SkillOutcome WaveSkill::execute(sim::Kitchen& kitchen) const {
  skills::Execution run(kitchen);
  if (const auto why = not_at(kitchen, user_)) return run.refuse(*why);
  Eigen::VectorXd raised;
  try {
    raised = arm_pose_with(kitchen.robot(), "tucked", kRaised);
  } catch (const sim::SimError& e) {
    return run.fail(std::string("cannot raise the hand: ") + e.what());
  }
  swing_about(run, raised, kWave, "cannot wave to the " + user_);
  return come_to_rest(run);
}

bool WaveSkill::apply_ideal(sim::SymbolicState& state) const { return state.robot_at == user_; }

}  // namespace saycan::household
