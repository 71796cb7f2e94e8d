#include "sim/robot_profile_check.hpp"

#include "sim/error.hpp"
#include "sim/finger_closure.hpp"
#include "sim/robot_bodies.hpp"
#include "sim/shape_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace saycan::sim {
namespace {

// The poses the skills move to: `tucked` to drive and rest, `carry` to drive holding something.
constexpr const char* kRequiredPoses[] = {"tucked", "carry"};

// m by which gripper.max_opening may exceed the gap measured between the open fingers: the
// distance solvers' error, far below what an object's size could be written to.
constexpr double kOpeningTolerance = 1e-4;

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string names(const RobotModel& model, const std::vector<int>& joints) {
  std::string out;
  for (int j : joints) out += (out.empty() ? "" : ", ") + model.joints()[j].name;
  return out.empty() ? "none" : out;
}

class Checker {
 public:
  Checker(const RobotProfile& profile, const std::filesystem::path& file, const RobotModel& model,
          const KinematicChain& arm)
      : profile_(profile),
        model_(model),
        arm_(arm),
        file_(file.filename().string()),
        urdf_(profile.urdf.filename().string()) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw SimError((file_.empty() ? "" : file_ + ": ") + key + ": " + what);
  }

  std::string limits(const Joint& joint) const {
    return "the limits of " + joint.name + " in " + urdf_ + ", [" + number(joint.lower) + ", " + number(joint.upper) +
           "]";
  }

  // A joint the gripper can open and close by: it moves, follows no other joint, is not one of
  // the arm's, and hangs from the gripper's link or a link below it.
  bool is_gripper_joint(int j) const {
    const Joint& joint = model_.joints()[j];
    const auto& chain = arm_.joints();
    return joint.moves() && joint.mimic_of < 0 && std::find(chain.begin(), chain.end(), j) == chain.end() &&
           model_.is_ancestor(model_.link_index(profile_.gripper_link), joint.parent_link);
  }

  void gripper_link() const {
    const std::string bad = "'" + profile_.gripper_link + "'";
    const int gripper = model_.find_link(profile_.gripper_link);
    if (gripper < 0) fail("gripper.link", bad + " is not a link of " + urdf_);
    // What the gripper holds is carried by the arm: a gripper link that a joint moves apart
    // from the tip (or that is the base's) would leave a held object behind.
    const int tip = arm_.tip_link();
    const bool above = model_.is_ancestor(gripper, tip);
    const int upper = above ? gripper : tip;
    int lower = above ? tip : gripper;
    bool fixed = model_.is_ancestor(upper, lower);
    for (; fixed && lower != upper; lower = model_.joints()[model_.links()[lower].parent_joint].parent_link)
      fixed = !model_.joints()[model_.links()[lower].parent_joint].moves();
    if (!fixed) {
      fail("gripper.link", bad + " does not move with arm.tip_link '" + profile_.arm_tip_link +
                               "'; expected the tip link or a link joined to it by fixed joints only");
    }
  }

  void finger_joint() const {
    const std::string key = "gripper.finger_joint";
    std::vector<int> allowed;
    for (int j = 0; j < static_cast<int>(model_.joints().size()); ++j)
      if (is_gripper_joint(j)) allowed.push_back(j);
    const std::string expected = "expected a moving joint below gripper.link '" + profile_.gripper_link +
                                 "' that is not on the arm and follows no other joint (in " + urdf_ + ": " +
                                 names(model_, allowed) + ")";
    const int j = model_.find_joint(profile_.finger_joint);
    const std::string bad = "'" + profile_.finger_joint + "'";
    if (j < 0) fail(key, bad + " is not a joint of " + urdf_ + "; " + expected);
    const Joint& joint = model_.joints()[j];
    const auto& chain = arm_.joints();
    if (!joint.moves()) fail(key, bad + " is a fixed joint; " + expected);
    if (std::find(chain.begin(), chain.end(), j) != chain.end()) fail(key, bad + " is a joint of the arm; " + expected);
    if (joint.mimic_of >= 0) fail(key, bad + " follows '" + model_.joints()[joint.mimic_of].name + "'; " + expected);
    if (!is_gripper_joint(j))
      fail(key, bad + " does not hang below gripper.link '" + profile_.gripper_link + "'; " + expected);
    for (auto [name, value] :
         {std::pair{"open", profile_.gripper_open}, std::pair{"closed", profile_.gripper_closed}}) {
      if (!(value >= joint.lower && value <= joint.upper))
        fail(std::string("gripper.") + name, number(value) + " is outside " + limits(joint));
    }
    if (profile_.gripper_closed == profile_.gripper_open) {
      fail("gripper.closed", number(profile_.gripper_closed) + " is gripper.open's value; expected another value in " +
                                 limits(joint) + ", where the fingers are closed");
    }
  }

  // The pick skills take what is no wider than max_opening: wider than the open fingers are
  // apart, an object would be held with the fingers inside it.
  void max_opening() const {
    const int j = model_.joint_index(profile_.finger_joint);
    const auto sides = finger_sides(model_, j);
    // One finger against a fixed jaw: nothing here to tell the gap by.
    if (sides.size() < 2) return;
    RobotBodies bodies(model_);
    Eigen::VectorXd q = model_.neutral_positions();
    q[model_.joints()[j].variable] = profile_.gripper_open;
    std::vector<Eigen::Isometry3d> poses;
    model_.link_transforms(q, poses);
    bodies.update(Eigen::Isometry3d::Identity(), poses);
    const auto on = [&](const std::vector<int>& side, int link) {
      return std::find(side.begin(), side.end(), link) != side.end();
    };
    double gap = std::numeric_limits<double>::infinity();
    std::string between;
    for (const auto& a : bodies.bodies()) {
      if (!on(sides[0], a.link)) continue;
      for (const auto& b : bodies.bodies()) {
        if (on(sides[0], b.link) || !on(finger_links(model_, j), b.link)) continue;
        if (const double d = shape_distance(a.object.get(), b.object.get()); d < gap) {
          gap = d;
          between = model_.links()[a.link].name + " and " + model_.links()[b.link].name;
        }
      }
    }
    if (!std::isfinite(gap)) return;  // fingers without collision geometry
    if (profile_.gripper_max_opening > gap + kOpeningTolerance) {
      fail("gripper.max_opening",
           number(profile_.gripper_max_opening) + " m is wider than the fingers open; expected at most " + number(gap) +
               " m, the gap between " + between + " at gripper.open (" + number(profile_.gripper_open) + ")");
    }
  }

  void poses() const {
    for (const char* name : kRequiredPoses) {
      if (!profile_.arm_poses.count(name)) {
        fail(std::string("poses.") + name, "missing; expected " + std::to_string(arm_.dof()) +
                                               " joint values of the arm (" + names(model_, arm_.joints()) + ")");
      }
    }
    for (const auto& [name, q] : profile_.arm_poses) {
      const std::string key = "poses." + name;
      if (q.size() != arm_.dof()) {
        fail(key, std::to_string(q.size()) + " values; expected " + std::to_string(arm_.dof()) +
                      ", one for each joint of the arm (" + names(model_, arm_.joints()) + ")");
      }
      for (int i = 0; i < arm_.dof(); ++i) {
        // A continuous joint's value wraps: any angle is a pose it can take.
        if (arm_.is_continuous(i)) continue;
        const Joint& joint = model_.joints()[arm_.joints()[i]];
        if (!(q[i] >= joint.lower && q[i] <= joint.upper))
          fail(key + "[" + std::to_string(i) + "]", number(q[i]) + " is outside " + limits(joint));
      }
    }
  }

  // Every arm motion is timed by these; the URDF holds them, but the profile is what makes
  // these joints the arm, so the error is the profile's.
  void arm_velocities() const {
    for (int j : arm_.joints()) {
      const Joint& joint = model_.joints()[j];
      if (!(std::isfinite(joint.max_velocity) && joint.max_velocity > 0)) {
        const char* unit = joint.type == JointType::Prismatic ? "m/s" : "rad/s";
        fail("arm", "joint " + joint.name + " of " + urdf_ + " has velocity limit " + number(joint.max_velocity) +
                        " (0 when none is given); expected a finite <limit velocity> above 0 " + unit);
      }
    }
  }

 private:
  const RobotProfile& profile_;
  const RobotModel& model_;
  const KinematicChain& arm_;
  std::string file_;
  std::string urdf_;
};

}  // namespace

void check_profile(const RobotProfile& profile, const std::filesystem::path& profile_file, const RobotModel& model,
                   const KinematicChain& arm) {
  const Checker check(profile, profile_file, model, arm);
  check.gripper_link();
  check.finger_joint();
  check.max_opening();
  check.poses();
  check.arm_velocities();
}

}  // namespace saycan::sim
