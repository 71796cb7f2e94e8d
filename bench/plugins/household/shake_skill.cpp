#include "shake_skill.hpp"

#include "arm_swing.hpp"
#include "come_to_rest.hpp"
#include "sim/error.hpp"
#include "skills/execution.hpp"
#include "stance.hpp"

namespace saycan::household {
namespace {

const Swing kShake = {"wrist_flex_joint", 0.3, 3};  // rad: enough to slosh, small enough to keep clear of the body

}  // namespace

ShakeSkill::ShakeSkill(const sim::SceneObject& object)
    : Skill("shake the " + object.name, {"shake", skills::attributes_of(object), std::nullopt}), object_(object.name) {}

skills::SkillOutcome ShakeSkill::execute(sim::Kitchen& kitchen) const {
  skills::Execution run(kitchen);
  if (const auto why = not_holding(kitchen, object_)) return run.refuse(*why);
  Eigen::VectorXd carry;
  try {
    carry = kitchen.robot().arm_pose("carry");
  } catch (const sim::SimError& e) {
    return run.fail(std::string("cannot shake the ") + object_ + ": " + e.what());
  }
  swing_about(run, carry, kShake, "cannot shake the " + object_);
  return come_to_rest(run);
}

bool ShakeSkill::apply_ideal(sim::SymbolicState& state) const { return state.holding == object_; }

}  // namespace saycan::household
