// A skill: a text the language model scores, a goal the affordance model encodes, an executor
// that acts in the simulated kitchen only through planned motions, and its ideal effect on
// the symbolic state (what the text promises when it is physically possible).
//
// Whether a skill can succeed is not written down anywhere: execution finds out, from IK,
// collisions, clutter, a closed drawer or an object that is not there.
#pragma once

#include "sim/kitchen.hpp"
#include "sim/symbolic_state.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>

namespace saycan::skills {

// What the affordance model reads of a skill: its family and the attributes of what it acts
// on, never its identity alone, so that a new object or location still gets a value.
struct ObjectAttributes {
  std::string name;
  std::string category;                            // drink, fruit, snack, cleaning, ...
  std::string shape;                               // box, cylinder, sphere
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // bounding box, m
  double mass = 0.0;                               // kg
};

struct LocationAttributes {
  std::string name;
  std::string kind;  // counter, table, person, bin
};

struct GoalDescriptor {
  std::string family;
  std::optional<ObjectAttributes> object;
  std::optional<LocationAttributes> location;
};

struct SkillOutcome {
  bool ok = false;
  std::string reason;     // why it failed, for a person and for the planner's history
  double duration = 0.0;  // simulated seconds
  // It failed before moving anything, because a precondition that the symbolic state decides
  // does not hold (the gripper holds something else, the robot is elsewhere): from the same
  // symbolic state it would refuse again, so the planner rules it out there at once.
  bool refused = false;
};

class Skill {
 public:
  virtual ~Skill() = default;

  const std::string& text() const { return text_; }
  const std::string& family() const { return goal_.family; }
  const GoalDescriptor& goal() const { return goal_; }

  virtual SkillOutcome execute(sim::Kitchen& kitchen) const = 0;
  // Applies the ideal effect and returns true when the text is possible in `state`;
  // returns false, leaving it as it was, when it is not.
  virtual bool apply_ideal(sim::SymbolicState& state) const = 0;

 protected:
  Skill(std::string text, GoalDescriptor goal) : text_(std::move(text)), goal_(std::move(goal)) {}

 private:
  std::string text_;
  GoalDescriptor goal_;
};

ObjectAttributes attributes_of(const sim::SceneObject& object);
LocationAttributes attributes_of(const sim::Location& location);

}  // namespace saycan::skills
