// The kitchen as the skills see it: the simulated robot in its scene, the drawers' slides
// (with what lies in them), objects that left the collision world (handed to the user,
// dropped in the trash can), the symbolic view derived from all that geometry, seeded
// randomisation of the whole state, and the noise model of a real robot.
//
// A Kitchen is copied to try a skill without changing the original, and one per thread.
#pragma once

#include "sim/simulated_robot.hpp"
#include "sim/symbolic_state.hpp"

#include <map>
#include <optional>
#include <random>
#include <string>

namespace saycan::sim {

// Off by default (tests are exact); benchmarks and data collection turn it on.
struct NoiseModel {
  bool enabled = false;
  double base_position_sigma = 0.02;  // m, after each navigation
  double base_heading_sigma = 0.03;   // rad
  double slip_base = 0.02;            // grasp slip probability, plus...
  double slip_per_width = 1.0;        // ...per metre of grasp width
  double slip_per_reach = 0.6;        // ...per metre the object lies beyond 0.4 m from the shoulder
};

class Kitchen {
 public:
  Kitchen(const Robot& robot, const Scene& scene, std::uint64_t seed = 1);

  SimulatedRobot& sim() { return sim_; }
  const SimulatedRobot& sim() const { return sim_; }
  const Scene& scene() const { return sim_.scene(); }
  const Robot& robot() const { return sim_.robot(); }
  CollisionWorld& world() { return sim_.world(); }

  NoiseModel noise;
  std::mt19937_64& rng() { return rng_; }

  // Derived from geometry.
  SymbolicState symbolic();
  std::optional<std::string> robot_location();
  std::string place_of(const std::string& object);
  Eigen::Isometry3d object_pose(const std::string& object);  // throws if it left the world

  // Drawers: 0 closed, travel fully open; objects inside move with the slide.
  double drawer_opening(const std::string& drawer) const;
  void set_drawer_opening(const std::string& drawer, double opening);
  bool drawer_open(const std::string& drawer) const;
  const Drawer* drawer_at(const std::string& location) const;  // the drawer of a location, if any

  // Pulls or pushes a drawer whose handle the gripper is at, to `opening`: the gripper grips
  // the handle and the tool moves in a straight line along the slide, the drawer and what lies
  // in it moving along. Nothing moves when the motion is impossible.
  MotionReport slide_drawer(const std::string& drawer, double opening);

  // Lets go of an object on whatever lies under it (a surface or a drawer's floor), upright.
  void settle(const std::string& object);

  // An object leaves the collision world for a place that is not a surface (the user's hand,
  // the trash can) or moves between such places (a bin emptied); the gripper must not hold it.
  void send_away(const std::string& object, const std::string& place);

  // Draws a new state: object placements over the surfaces (some at the back edge where the
  // arm barely reaches, some crowded), objects in the drawer, handed over or thrown away, the
  // drawer's state, the robot's location and what it holds.
  void randomize();

  // Perturbs the base after a navigation when the noise model is on (never into contact).
  void perturb_base();

  // Setting up a given state (benchmark instructions, tests). Puts an object where a person
  // setting the scene would: at a free spot of a surface or a drawer within easy reach of
  // where the robot works there, or in the user's hand or the trash can. Throws SimError,
  // changing nothing, when the object is held or there is no free spot.
  void place(const std::string& object, const std::string& place);
  // Stands the robot at a location's navigation pose; throws SimError when it would collide.
  void stand_at(const std::string& location);
  // Puts an object that is in the world into the empty gripper, hanging as a top-down grasp
  // holds it, the arm in its carry pose. Returns false, changing nothing, when the gripper is
  // full, the object is not in the world or too wide, or holding it would collide.
  bool hold(const std::string& object);

 private:
  // Anywhere on the surface, or with `within_easy_reach` only where the arm reaches it
  // comfortably from the location's working line.
  bool place_object(const SceneObject& object, const std::string& place, bool within_easy_reach = false);

  SimulatedRobot sim_;
  std::map<std::string, double> drawer_openings_;
  std::map<std::string, std::string> away_;  // object -> place outside the world
  std::mt19937_64 rng_;
};

}  // namespace saycan::sim
