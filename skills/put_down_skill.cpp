#include "skills/put_down_skill.hpp"

#include "sim/drawer_placement.hpp"
#include "sim/grasp_pose.hpp"
#include "skills/execution.hpp"
#include "skills/pick_skill.hpp"
#include "skills/skill_family.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace saycan::skills {
namespace {

constexpr int kSpotSamples = 200;       // candidate spots drawn on the surface
constexpr int kSpotAttempts = 6;        // of those, how many are tried with the arm
constexpr double kComfortReach = 0.62;  // m from the arm's base: spots beyond are not tried
constexpr double kComfortTurn = 1.2;    // rad either side of the robot's heading
constexpr double kNearestSpot = 0.3;    // m: nearer, the arm would fold onto the robot
constexpr double kSpotClearance = 0.01;
constexpr double kOpenFingers = 0.02;  // m the fingers open past an object they let go

double footprint(const sim::SceneObject& o) {
  const auto a = attributes_of(o);
  return 0.5 * a.size.head<2>().norm();
}

// Within the ring of spots the arm reaches comfortably from `shoulder`, ahead of `heading`.
bool in_comfortable_reach(const Eigen::Vector2d& shoulder, double heading, const Eigen::Vector2d& xy) {
  const Eigen::Vector2d arm = xy - shoulder;
  const double turn = std::remainder(std::atan2(arm.y(), arm.x()) - heading, 2.0 * std::numbers::pi);
  return arm.norm() >= kNearestSpot && arm.norm() <= kComfortReach && std::abs(turn) <= kComfortTurn;
}

// Where the arm's base stands over the floor, in the frame of the robot's base.
Eigen::Vector2d shoulder_offset(sim::Kitchen& kitchen) {
  auto& world = kitchen.world();
  const sim::BasePose now = kitchen.sim().state().base;
  world.pose(kitchen.sim().state());
  const Eigen::Vector2d shoulder = world.link_poses_world()[kitchen.robot().arm->base_link()].translation().head<2>();
  return Eigen::Rotation2Dd(-now.theta) * (shoulder - Eigen::Vector2d(now.x, now.y));
}

Eigen::Vector2d shoulder_at(const sim::BasePose& base, const Eigen::Vector2d& offset) {
  return Eigen::Vector2d(base.x, base.y) + Eigen::Rotation2Dd(base.theta) * offset;
}

Eigen::Vector2d anywhere_on(const sim::Surface& surface, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double x = surface.min.x() + (surface.max.x() - surface.min.x()) * unit(rng);
  return {x, surface.min.y() + (surface.max.y() - surface.min.y()) * unit(rng)};
}

}  // namespace

PutDownSkill::PutDownSkill(const sim::SceneObject& object, KitchenLayout layout)
    : Skill("put down the " + object.name, {family::kPutDown, attributes_of(object), std::nullopt}),
      object_(object.name),
      layout_(std::move(layout)) {}

SkillOutcome PutDownSkill::execute(sim::Kitchen& kitchen) const {
  Execution run(kitchen);
  auto& sim = kitchen.sim();
  const auto& held = sim.held();
  if (!held) return run.refuse("the gripper holds nothing");
  if (*held != object_) return run.refuse("the gripper holds the " + *held + ", not the " + object_);
  const auto here = kitchen.robot_location();
  if (!here) return run.refuse("the robot is at no place where things can be put down");
  const auto& location = kitchen.scene().location(*here);

  const auto& object = kitchen.scene().object(object_);
  Placement placement{kitchen.world().held_pose(sim.state()).linear(), Eigen::Vector2d::Constant(footprint(object))};
  if (const auto* drawer = kitchen.drawer_at(*here); drawer && kitchen.drawer_open(drawer->name)) {
    // It goes in as the kitchen lays one there, a box turned about the vertical by the wrist.
    const auto lying = sim::drawer_placement(*drawer, object, kitchen.robot().gripper);
    if (object.shape.kind == sim::Shape::Kind::Box) {
      const Eigen::Matrix3d held = placement.orientation;
      const double turn = std::remainder(lying.heading - std::atan2(held(1, 0), held(0, 0)), std::numbers::pi);
      placement.orientation = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * held;
    }
    placement.half = lying.half;
    sim::Surface inside = lying.floor;
    const Eigen::Vector3d slide = drawer->axis * kitchen.drawer_opening(drawer->name);
    inside.min += slide.head<2>();
    inside.max += slide.head<2>();
    inside.height += slide.z();
    std::string last_failure;
    if (const auto placed = place_within_reach(kitchen, run, inside, placement, /*in_drawer=*/true, last_failure))
      return *placed;
    return cannot_place(run, "the " + drawer->name, last_failure);
  }
  if (location.surface) return place_on(kitchen, run, location, placement);
  if (!location.release) return run.refuse("there is nowhere to put the " + object_ + " down at the " + location.name);

  // Into a hand or a bin: the object is let go where the location says.
  const Eigen::Isometry3d tool = sim.tip_pose();
  const Eigen::Isometry3d held_pose = kitchen.world().held_pose(sim.state());
  Eigen::Isometry3d target = held_pose;
  target.translation() = *location.release;
  if (!run.reach(target * held_pose.inverse() * tool, "cannot reach over the " + location.name)) {
    run.recover();
    return run.outcome();
  }
  sim.release();
  kitchen.send_away(object_, location.name);
  run.tuck("cannot tuck the arm");
  return run.outcome();
}

SkillOutcome PutDownSkill::place_on(sim::Kitchen& kitchen, Execution& run, const sim::Location& location,
                                    const Placement& placement) const {
  const sim::Surface& surface = *location.surface;
  std::string last_failure;
  if (const auto placed = place_within_reach(kitchen, run, surface, placement, /*in_drawer=*/false, last_failure))
    return *placed;
  // Nothing free within reach where the robot stands (a cluttered front row): it slides along
  // the surface to stand before a free spot, and tries once more.
  if (last_failure.empty()) {
    if (const auto spot = free_spot(kitchen, location, placement)) {
      if (!run.navigate(kitchen.scene().approach_pose(location, *spot), "cannot move along the " + location.name)) {
        run.recover();
        return run.outcome();
      }
      if (const auto again = place_within_reach(kitchen, run, surface, placement, /*in_drawer=*/false, last_failure))
        return *again;
    }
  }
  return cannot_place(run, "the " + location.name, last_failure);
}

SkillOutcome PutDownSkill::cannot_place(Execution& run, const std::string& where,
                                        const std::string& last_failure) const {
  run.fail("cannot put the " + object_ + " down on " + where + ": " +
           (last_failure.empty() ? "no free spot within reach" : last_failure));
  run.recover();
  return run.outcome();
}

std::vector<std::pair<Eigen::Vector2d, double>> PutDownSkill::others_on(sim::Kitchen& kitchen) const {
  std::vector<std::pair<Eigen::Vector2d, double>> others;
  for (const auto& o : kitchen.scene().objects()) {
    if (o.name != object_ && kitchen.world().has_obstacle(o.name))
      others.emplace_back(kitchen.world().obstacle_pose(o.name).translation().head<2>(), footprint(o));
  }
  return others;
}

std::vector<Eigen::Vector2d> PutDownSkill::drawer_spots(
    sim::Kitchen& kitchen, const sim::Surface& strip, const Placement& placement, const Eigen::Vector2d& shoulder,
    const std::vector<std::pair<Eigen::Vector2d, double>>& others) const {
  // Opening a drawer bares only a strip of its floor, which few spots drawn on the ring meet:
  // they are drawn on the strip and kept in the ring. Laid against a wall or what lies there
  // already, an object leaves the rest of the strip in one piece for the next.
  const double radius = footprint(kitchen.scene().object(object_));
  const double heading = kitchen.sim().state().base.theta;
  std::vector<std::pair<double, Eigen::Vector2d>> by_slack;
  for (int sample = 0; sample < kSpotSamples; ++sample) {
    const Eigen::Vector2d xy = anywhere_on(strip, kitchen.rng());
    if (!in_comfortable_reach(shoulder, heading, xy) || !clear_at(others, strip, xy, placement.half, radius)) continue;
    const double slack = slack_at(others, strip, xy, placement.half, radius);
    if (slack >= 0.0) by_slack.emplace_back(slack, xy);
  }
  std::sort(by_slack.begin(), by_slack.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::Vector2d> spots;
  for (const auto& entry : by_slack) spots.push_back(entry.second);
  return spots;
}

double PutDownSkill::slack_at(const std::vector<std::pair<Eigen::Vector2d, double>>& others,
                              const sim::Surface& surface, const Eigen::Vector2d& xy, const Eigen::Vector2d& half,
                              double radius) {
  // Along the surface's length only: across a drawer's shallow strip every spot is tight.
  const Eigen::Vector2d size = surface.max - surface.min;
  const int length = size.x() >= size.y() ? 0 : 1;
  double slack =
      std::min(xy[length] - (surface.min[length] + half[length]), (surface.max[length] - half[length]) - xy[length]) -
      kOpenFingers;
  for (const auto& [p, r] : others) slack = std::min(slack, (p - xy).norm() - (r + radius + kSpotClearance));
  return slack;
}

bool PutDownSkill::clear_at(const std::vector<std::pair<Eigen::Vector2d, double>>& others, const sim::Surface& surface,
                            const Eigen::Vector2d& xy, const Eigen::Vector2d& half, double radius) {
  if ((xy.array() < surface.min.array() + half.array()).any() ||
      (xy.array() > surface.max.array() - half.array()).any())
    return false;
  for (const auto& [p, r] : others) {
    if ((p - xy).norm() <= r + radius + kSpotClearance) return false;
  }
  return true;
}

std::optional<Eigen::Vector2d> PutDownSkill::free_spot(sim::Kitchen& kitchen, const sim::Location& location,
                                                       const Placement& placement) const {
  // A free spot at the back of a deep surface is out of reach from any place along its edge:
  // only a spot within the ring of the place the robot would slide to is worth the slide.
  const sim::Surface& surface = *location.surface;
  const double radius = footprint(kitchen.scene().object(object_));
  const auto others = others_on(kitchen);
  const Eigen::Vector2d offset = shoulder_offset(kitchen);
  for (int sample = 0; sample < kSpotSamples; ++sample) {
    const Eigen::Vector2d xy = anywhere_on(surface, kitchen.rng());
    if (!clear_at(others, surface, xy, placement.half, radius)) continue;
    const sim::BasePose before = kitchen.scene().approach_pose(location, xy);
    if (in_comfortable_reach(shoulder_at(before, offset), before.theta, xy)) return xy;
  }
  return std::nullopt;
}

std::optional<SkillOutcome> PutDownSkill::place_within_reach(sim::Kitchen& kitchen, Execution& run,
                                                             const sim::Surface& surface, const Placement& placement,
                                                             bool in_drawer, std::string& last_failure) const {
  auto& sim = kitchen.sim();
  auto& world = kitchen.world();
  const auto& object = kitchen.scene().object(object_);
  const double radius = footprint(object);
  const Eigen::Isometry3d tool = sim.tip_pose();
  const Eigen::Isometry3d held_pose = world.held_pose(sim.state());
  const Eigen::Isometry3d tool_from_object = held_pose.inverse() * tool;

  const auto others = others_on(kitchen);
  const Eigen::Vector2d shoulder = shoulder_at(sim.state().base, shoulder_offset(kitchen));
  // Spots in the arm's comfortable ring ahead of the robot, on the surface, clear of what
  // stands there already; in a drawer, the tightest of those first (drawer_spots).
  const auto tight =
      in_drawer ? drawer_spots(kitchen, surface, placement, shoulder, others) : std::vector<Eigen::Vector2d>{};
  std::size_t next_tight = 0;
  int sample = 0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto next_spot = [&]() -> std::optional<Eigen::Vector2d> {
    if (in_drawer) return next_tight < tight.size() ? std::optional(tight[next_tight++]) : std::nullopt;
    while (sample++ < kSpotSamples) {
      const double angle = sim.state().base.theta + (unit(kitchen.rng()) - 0.5) * 2.0 * kComfortTurn;
      const double distance = kNearestSpot + (kComfortReach - kNearestSpot) * std::sqrt(unit(kitchen.rng()));
      const Eigen::Vector2d xy = shoulder + distance * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      if (clear_at(others, surface, xy, placement.half, radius)) return xy;
    }
    return std::nullopt;
  };
  for (int attempts = 0; attempts < kSpotAttempts; ++attempts) {
    const auto xy = next_spot();
    if (!xy) break;
    // The object turned as the fingers can hold it alike comes down with the arm otherwise
    // folded: where one way the wrist meets the drawer's wall, another may clear it.
    const Eigen::Vector3d spot(xy->x(), xy->y(), surface.height + 0.5 * object.height() + 2e-3);
    for (const double turn : sim::holding_turns(object)) {
      Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
      target.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * placement.orientation;
      target.translation() = spot;
      const Eigen::Isometry3d place = target * tool_from_object;
      const auto approach = sim.approach_from_above(place, kApproachDistance);
      if (!approach.above.ok || !approach.down.ok) {
        last_failure = approach.above.ok ? approach.down.reason : approach.above.reason;
        continue;
      }
      sim.release();
      kitchen.settle(object_);
      run.straight(Eigen::Translation3d(0, 0, kApproachDistance) * place, "cannot lift the gripper off the " + object_);
      run.tuck("cannot tuck the arm");
      return run.outcome();
    }
  }
  return std::nullopt;
}

bool PutDownSkill::apply_ideal(sim::SymbolicState& state) const {
  if (state.holding != object_ || !state.robot_at) return false;
  std::string destination = *state.robot_at;
  if (auto d = layout_.location_drawer.find(*state.robot_at); d != layout_.location_drawer.end()) {
    if (auto open = state.drawers_open.find(d->second); open != state.drawers_open.end() && open->second)
      destination = d->second;
  }
  state.objects[object_] = destination;
  state.holding.reset();
  return true;
}

}  // namespace saycan::skills
