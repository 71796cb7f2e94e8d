// What the value function sees. The state stream reads the kitchen from the point of view of
// one object (the skill's, or none): features of the whole state (where the robot is, what it
// holds, the drawers) followed by that object's (its place, its pose relative to the arm, how
// near the surface's edges and other objects it is). The same state network runs over every
// object, so an object never seen in training is read like the ones that were. The goal
// stream reads the skill's family and the attributes of its object and location, never its
// identity, so an unseen skill still gets a value.
//
// The layout (vocabularies and block sizes) depends on the scene; it is written into the
// model file so that a model is never used with a scene it does not fit.
#pragma once

#include "sim/kitchen.hpp"
#include "skills/skill.hpp"

#include <optional>
#include <string>
#include <vector>

namespace saycan::affordance {

class FeatureLayout {
 public:
  explicit FeatureLayout(const sim::Scene& scene);

  int state_size() const { return global_size() + object_size(); }
  int goal_size() const;
  // A canonical text of the vocabularies and sizes: equal layouts have equal descriptions.
  std::string describe() const;

  // The state as seen for `object` (nullopt: for a skill that acts on no object).
  std::vector<float> state(sim::Kitchen& kitchen, const std::optional<std::string>& object) const;
  // The same for several objects at once, one row each: what they share is computed once.
  void states(sim::Kitchen& kitchen, const std::vector<std::optional<std::string>>& objects,
              Eigen::MatrixXf& out) const;
  std::vector<float> goal(const skills::GoalDescriptor& goal) const;

  // The object a skill's value is read for: its goal's object, if any.
  static std::optional<std::string> object_of(const skills::GoalDescriptor& goal);

 private:
  int global_size() const;
  int object_size() const;

  std::vector<std::string> locations_;
  std::vector<std::string> drawers_;
  std::vector<std::string> places_;      // locations, drawers, gripper, floor
  std::vector<std::string> families_;    // the built-in ones; anything else is "other"
  std::vector<std::string> categories_;  // of the scene's objects, and "other"
  std::vector<std::string> shapes_;
  std::vector<std::string> kinds_;  // of the scene's locations, and "other"
  Eigen::Vector2d floor_min_, floor_max_;
};

}  // namespace saycan::affordance
