#include "skills/drawer_skill.hpp"

#include "skills/execution.hpp"
#include "skills/pick_skill.hpp"
#include "skills/skill_family.hpp"

namespace saycan::skills {
namespace {

constexpr double kOperatingDistance = 1.0;  // m from where the base stands to work the drawer
constexpr int kSlideAttempts = 2;           // tries of the slide, each from where the base stands anew

// The tool faces the handle along the slide, fingers closing vertically across the bar.
Eigen::Isometry3d handle_grip(const sim::Drawer& d, double opening) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = -d.axis;
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ();
  pose.linear().col(0) = y.cross(z);
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = d.handle + d.axis * opening;
  return pose;
}

}  // namespace

DrawerSkill::DrawerSkill(const sim::Drawer& drawer, const sim::Location& location, bool open)
    : Skill((open ? "open the " : "close the ") + drawer.name,
            {open ? family::kOpenDrawer : family::kCloseDrawer, std::nullopt, attributes_of(location)}),
      drawer_(drawer.name),
      location_(location.name),
      open_(open) {}

SkillOutcome DrawerSkill::execute(sim::Kitchen& kitchen) const {
  Execution run(kitchen);
  auto& sim = kitchen.sim();
  const sim::Drawer* drawer = nullptr;
  for (const auto& d : kitchen.scene().drawers()) drawer = d.name == drawer_ ? &d : drawer;
  if (drawer == nullptr) return run.refuse("the scene has no " + drawer_);
  if (const auto& held = sim.held())
    return run.refuse("the gripper holds the " + *held + " and cannot take the handle");
  const double opening = kitchen.drawer_opening(drawer_);
  const double target = open_ ? drawer->travel : 0.0;
  if (std::abs(opening - target) < 1e-3)
    return run.refuse("the " + drawer_ + " is already " + (open_ ? "open" : "closed"));
  const auto& base = sim.state().base;
  if (std::hypot(base.x - drawer->approach.x, base.y - drawer->approach.y) > kOperatingDistance) {
    return run.fail("the " + drawer_ + " is out of reach from here (it is at the " + location_ + ")");
  }
  const Eigen::Translation3d clear_of_handle(drawer->axis * kApproachDistance);
  // Where the base stopped a little off, the arm may not follow the straight line back off the
  // handle; the base then backs away along the slide, carrying the open gripper off the handle
  // as that line would have, and the drawer stays worked.
  const auto let_go = [&] {
    const Eigen::Isometry3d away = clear_of_handle * handle_grip(*drawer, kitchen.drawer_opening(drawer_));
    if (sim.move_arm_straight(away).ok) return true;
    sim::BasePose back = sim.state().base;
    back.x += clear_of_handle.x();
    back.y += clear_of_handle.y();
    return run.step(sim.move_base(back), "cannot let go of the " + drawer_ + " handle");
  };
  const std::string slide_failure =
      open_ ? "cannot pull the " + drawer_ + " open" : "cannot push the " + drawer_ + " closed";
  for (int attempt = 1;; ++attempt) {
    if (!run.navigate(drawer->approach, "cannot stand in front of the " + drawer_)) return run.outcome();
    const Eigen::Isometry3d grip = handle_grip(*drawer, opening);
    if (!run.reach(clear_of_handle * grip, "cannot reach the " + drawer_ + " handle") ||
        !run.straight(grip, "cannot take the " + drawer_ + " handle")) {
      run.recover();
      return run.outcome();
    }
    const sim::MotionReport slid = kitchen.slide_drawer(drawer_, target);
    // From some of the poses the base stops at, the slide folds the forearm onto the wrist: the
    // arm lets go and the base stands anew, a little off elsewhere, for one more try.
    if (slid.ok || attempt == kSlideAttempts) {
      run.step(slid, slide_failure);
      break;
    }
    if (!let_go() || !run.tuck("cannot tuck the arm")) {
      run.recover();
      return run.outcome();
    }
  }
  let_go();
  run.tuck("cannot tuck the arm");
  return run.outcome();
}

bool DrawerSkill::apply_ideal(sim::SymbolicState& state) const {
  auto it = state.drawers_open.find(drawer_);
  if (it == state.drawers_open.end() || it->second == open_ || state.holding || state.robot_at != location_)
    return false;
  it->second = open_;
  return true;
}

}  // namespace saycan::skills
