#include "wipe_table_skill.hpp"

#include "skills/execution.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace saycan::examples {
namespace {

constexpr int kStrokes = 3;               // parallel strokes, nearest the robot first
constexpr double kNearestStroke = 0.38;   // m ahead of the arm's base: nearer, the arm folds onto the robot
constexpr double kReach = 0.62;           // m from the arm's base that the arm reaches comfortably
constexpr double kFarthestStroke = 0.56;  // m: farther, a stroke within reach is too short to matter
constexpr double kHover = 0.01;           // m between the sponge and the table top
constexpr double kApproach = 0.08;        // m above a stroke's start and end
constexpr double kClearance = 0.02;       // m kept from what stands on the table, around and above
constexpr double kShortestStroke = 0.08;  // m
constexpr double kEdgeInset = 0.005;      // m between the outermost strokes and the table's edges

struct Interval {
  double from, to;
  double lift = 0.0;  // of a blocked interval: how high the sponge goes over it
};

// The radius of an object's footprint on a surface.
double footprint(const sim::SceneObject& object) { return 0.5 * skills::attributes_of(object).size.head<2>().norm(); }

// The part of the line origin + s * direction inside the rectangle, within `range`, or nothing.
std::optional<Interval> clip(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                             const Eigen::Vector2d& min, const Eigen::Vector2d& max, Interval range) {
  for (int a = 0; a < 2; ++a) {
    if (std::abs(direction[a]) < 1e-9) {
      if (origin[a] < min[a] || origin[a] > max[a]) return std::nullopt;
      continue;
    }
    double lo = (min[a] - origin[a]) / direction[a], hi = (max[a] - origin[a]) / direction[a];
    if (lo > hi) std::swap(lo, hi);
    range = {std::max(range.from, lo), std::min(range.to, hi)};
  }
  if (range.to - range.from < kShortestStroke) return std::nullopt;
  return range;
}

// Blocked intervals sorted and merged where they overlap, each as high as its highest part.
std::vector<Interval> merge(std::vector<Interval> blocked) {
  std::sort(blocked.begin(), blocked.end(), [](const Interval& a, const Interval& b) { return a.from < b.from; });
  std::vector<Interval> merged;
  for (const auto& b : blocked) {
    if (!merged.empty() && b.from <= merged.back().to) {
      merged.back().to = std::max(merged.back().to, b.to);
      merged.back().lift = std::max(merged.back().lift, b.lift);
    } else {
      merged.push_back(b);
    }
  }
  return merged;
}

// Where the sponge's centre goes: x, y in the floor plane and z, how far above wiping height.
using Stroke = std::vector<Eigen::Vector3d>;

// Strokes across the robot's front at growing distances, each cut to the part of the table top
// within reach where the whole sponge stays on it. The sponge wipes along a stroke and hops
// over what stands in the way, as a person's hand would; a stroke starts and ends on clear
// table, and every other one runs back, so that one ends near where the next begins.
std::vector<Stroke> plan_strokes(sim::Kitchen& kitchen, const sim::Surface& surface, const std::string& sponge) {
  auto& world = kitchen.world();
  world.pose(kitchen.sim().state());
  const Eigen::Vector2d shoulder = world.link_poses_world()[kitchen.robot().arm->base_link()].translation().head<2>();
  const double heading = kitchen.sim().state().base.theta;
  const Eigen::Vector2d ahead(std::cos(heading), std::sin(heading)), across(-std::sin(heading), std::cos(heading));
  const double margin = footprint(kitchen.scene().object(sponge));
  const Eigen::Vector2d min = surface.min + Eigen::Vector2d::Constant(margin),
                        max = surface.max - Eigen::Vector2d::Constant(margin);

  // The strokes span the depths straight ahead that are both within reach and on the table,
  // a little inside its edges: a stroke on the very edge, at a heading a hair off the table's
  // axes, would leave the table after a few millimetres.
  const Eigen::Vector2d inset = Eigen::Vector2d::Constant(kEdgeInset);
  const auto depths = clip(shoulder, ahead, min + inset, max - inset, {kNearestStroke, kFarthestStroke});
  if (!depths) return {};

  std::vector<Stroke> strokes;
  for (int k = 0; k < kStrokes; ++k) {
    const double distance = depths->from + (depths->to - depths->from) * k / (kStrokes - 1);
    const Eigen::Vector2d origin = shoulder + distance * ahead;
    const double half = std::sqrt(kReach * kReach - distance * distance);
    auto free = clip(origin, across, min, max, {-half, half});
    if (!free) continue;
    std::vector<Interval> blocked;
    for (const auto& o : kitchen.scene().objects()) {
      if (o.name == sponge || !world.has_obstacle(o.name)) continue;
      const Eigen::Vector3d at = world.obstacle_pose(o.name).translation();
      const Eigen::Vector2d offset = at.head<2>() - origin;
      const double keep = footprint(o) + margin + kClearance, aside = offset.dot(ahead);
      if (std::abs(aside) >= keep) continue;
      const double along = offset.dot(across), reach = std::sqrt(keep * keep - aside * aside);
      const double top = at.z() + 0.5 * o.height() - surface.height;
      blocked.push_back({along - reach, along + reach, top + kClearance - kHover});
    }
    std::vector<Interval> hops;
    for (const auto& b : merge(blocked)) {
      if (b.to <= free->from || b.from >= free->to) continue;
      if (b.from <= free->from) free->from = b.to;  // start and end on clear table
      else if (b.to >= free->to) free->to = b.from;
      else hops.push_back(b);
    }
    if (free->to - free->from < kShortestStroke) continue;

    const auto point = [&](double s, double lift) {
      const Eigen::Vector2d xy = origin + s * across;
      return Eigen::Vector3d(xy.x(), xy.y(), lift);
    };
    Stroke stroke = {point(free->from, 0.0)};
    for (const auto& h : hops) {
      for (const auto& p : {point(h.from, 0.0), point(h.from, h.lift), point(h.to, h.lift), point(h.to, 0.0)})
        stroke.push_back(p);
    }
    stroke.push_back(point(free->to, 0.0));
    if (k % 2 == 1) std::reverse(stroke.begin(), stroke.end());
    strokes.push_back(std::move(stroke));
  }
  return strokes;
}

}  // namespace

WipeTableSkill::WipeTableSkill(const sim::Location& table, const sim::SceneObject& sponge)
    : Skill("wipe the " + table.name, {"wipe", std::nullopt, skills::attributes_of(table)}),
      table_(table.name),
      sponge_(sponge.name) {}

skills::SkillOutcome WipeTableSkill::execute(sim::Kitchen& kitchen) const {
  skills::Execution run(kitchen);
  auto& sim = kitchen.sim();
  if (sim.held() != sponge_) return run.refuse("the gripper must hold the " + sponge_);
  if (const auto here = kitchen.robot_location(); here != table_) {
    return run.refuse("the robot must be at the " + table_ + " (it is " +
                      (here ? "at the " + *here : "between locations") + ")");
  }
  const auto& surface = *kitchen.scene().location(table_).surface;
  const auto strokes = plan_strokes(kitchen, surface, sponge_);
  if (strokes.empty()) return run.fail("no part of the " + table_ + " is within reach");

  // The sponge keeps the orientation it was grasped in; the tool goes wherever that puts it.
  const Eigen::Isometry3d held = kitchen.world().held_pose(sim.state());
  const Eigen::Isometry3d sponge_to_tool = held.inverse() * sim.tip_pose();
  const double height = surface.height + 0.5 * kitchen.scene().object(sponge_).height() + kHover;
  const auto tool_at = [&](const Eigen::Vector3d& p, double lift) {
    Eigen::Isometry3d sponge = held;
    sponge.translation() = Eigen::Vector3d(p.x(), p.y(), height + p.z() + lift);
    return sponge * sponge_to_tool;
  };

  // Above the stroke's start, down, along it, up. A stroke the arm cannot make is left out
  // (the next is planned from wherever the arm stopped); the wipe fails only if none was made.
  const auto wipe = [&](const Stroke& stroke) {
    auto report = sim.move_arm_to_pose(tool_at(stroke.front(), kApproach));
    for (const auto& p : stroke) {
      if (report.ok) report = sim.move_arm_straight(tool_at(p, 0.0));
    }
    if (report.ok) report = sim.move_arm_straight(tool_at(stroke.back(), kApproach));
    return report;
  };
  int wiped = 0;
  std::string last_failure;
  for (const auto& s : strokes) {
    const auto report = wipe(s);
    if (report.ok) ++wiped;
    else last_failure = report.reason;
  }
  if (wiped == 0) {
    run.fail("cannot wipe the " + table_ + ": " + last_failure);
    run.recover();
    return run.outcome();
  }
  run.tuck("cannot tuck the arm");
  return run.outcome();
}

bool WipeTableSkill::apply_ideal(sim::SymbolicState& state) const {
  return state.holding == sponge_ && state.robot_at == table_;
}

}  // namespace saycan::examples
