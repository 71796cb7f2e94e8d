#include "weigh_skill.hpp"

#include "come_to_rest.hpp"
#include "skills/execution.hpp"
#include "stance.hpp"

namespace saycan::household {
namespace {

constexpr double kLift = 0.04;  // m above the carry pose, which is near the top of what the arm reaches straight up

}  // namespace

WeighSkill::WeighSkill(const sim::SceneObject& object)
    : Skill("weigh the " + object.name, {"weigh", skills::attributes_of(object), std::nullopt}), object_(object.name) {}

skills::SkillOutcome WeighSkill::execute(sim::Kitchen& kitchen) const {
  skills::Execution run(kitchen);
  if (const auto why = not_holding(kitchen, object_)) return run.refuse(*why);
  if (!run.tuck("cannot bring the " + object_ + " to the carry pose")) return run.outcome();
  const Eigen::Isometry3d carried = kitchen.sim().tip_pose();
  const Eigen::Isometry3d lifted = Eigen::Translation3d(0, 0, kLift) * carried;
  if (run.straight(lifted, "cannot lift the " + object_ + " to weigh it"))
    run.straight(carried, "cannot lower the " + object_);
  return come_to_rest(run);
}

bool WeighSkill::apply_ideal(sim::SymbolicState& state) const { return state.holding == object_; }

}  // namespace saycan::household
