// "put down the coke can": on a free spot of the surface where the robot is (found by
// sampling), into the open drawer at the drawer's location, into the user's hand or into the
// trash can, wherever the robot stands; then the arm tucks.
#pragma once

#include "skills/kitchen_layout.hpp"
#include "skills/skill.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace saycan::skills {

class Execution;

class PutDownSkill : public Skill {
 public:
  PutDownSkill(const sim::SceneObject& object, KitchenLayout layout);
  SkillOutcome execute(sim::Kitchen& kitchen) const override;
  bool apply_ideal(sim::SymbolicState& state) const override;

 private:
  // How the object is set down: its orientation in the world, and the half-extents of its
  // footprint along the world's x and y that must stay on the surface.
  struct Placement {
    Eigen::Matrix3d orientation;
    Eigen::Vector2d half;
  };
  // On the location's surface, from where the robot stands; when nothing is free within reach,
  // from before a free spot further along.
  SkillOutcome place_on(sim::Kitchen& kitchen, Execution& run, const sim::Location& location,
                        const Placement& placement) const;
  // The failure of putting it down on `where`, with the last reason the arm gave.
  SkillOutcome cannot_place(Execution& run, const std::string& where, const std::string& last_failure) const;
  // The outcome once the object is down; nothing when no spot in reach took it. last_failure
  // then says why the last try with the arm failed, or stays empty when no spot was free.
  // `in_drawer`: the surface is the strip of a drawer's floor that opening bares.
  std::optional<SkillOutcome> place_within_reach(sim::Kitchen& kitchen, Execution& run, const sim::Surface& surface,
                                                 const Placement& placement, bool in_drawer,
                                                 std::string& last_failure) const;
  // Spots of a drawer's bared strip within the arm's comfortable reach, clear of what lies
  // there, the tightest first.
  std::vector<Eigen::Vector2d> drawer_spots(sim::Kitchen& kitchen, const sim::Surface& strip,
                                            const Placement& placement, const Eigen::Vector2d& shoulder,
                                            const std::vector<std::pair<Eigen::Vector2d, double>>& others) const;
  // A spot of the location's surface clear of what stands there, within the arm's comfortable
  // reach from the place along the surface's edge before it.
  std::optional<Eigen::Vector2d> free_spot(sim::Kitchen& kitchen, const sim::Location& location,
                                           const Placement& placement) const;
  // Where the other objects stand, with their footprint radii.
  std::vector<std::pair<Eigen::Vector2d, double>> others_on(sim::Kitchen& kitchen) const;
  // How far the footprint at xy is from the ends of the surface's length and from the others
  // (negative: it overlaps them).
  static double slack_at(const std::vector<std::pair<Eigen::Vector2d, double>>& others, const sim::Surface& surface,
                         const Eigen::Vector2d& xy, const Eigen::Vector2d& half, double radius);
  static bool clear_at(const std::vector<std::pair<Eigen::Vector2d, double>>& others, const sim::Surface& surface,
                       const Eigen::Vector2d& xy, const Eigen::Vector2d& half, double radius);

  std::string object_;
  KitchenLayout layout_;
};

}  // namespace saycan::skills
