#include "affordance/features.hpp"

#include "skills/skill_family.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace saycan::affordance {
namespace {

constexpr double kClutterRadius = 0.10;  // m: other objects this near crowd a grasp

void one_hot(std::vector<float>& out, const std::vector<std::string>& vocabulary, const std::string& value) {
  const auto it = std::find(vocabulary.begin(), vocabulary.end(), value);
  for (std::size_t i = 0; i < vocabulary.size(); ++i)
    out.push_back(it != vocabulary.end() && it - vocabulary.begin() == static_cast<long>(i) ? 1.0f : 0.0f);
  // A value outside the vocabulary lands on its last entry, "other", when it has one.
  if (it == vocabulary.end() && !vocabulary.empty() && vocabulary.back() == "other") out[out.size() - 1] = 1.0f;
}

std::vector<std::string> with_other(std::set<std::string> values) {
  std::vector<std::string> v(values.begin(), values.end());
  v.push_back("other");
  return v;
}

}  // namespace

FeatureLayout::FeatureLayout(const sim::Scene& scene) : floor_min_(scene.floor_min()), floor_max_(scene.floor_max()) {
  std::set<std::string> categories, kinds;
  for (const auto& l : scene.locations()) {
    locations_.push_back(l.name);
    kinds.insert(l.kind);
  }
  for (const auto& d : scene.drawers()) drawers_.push_back(d.name);
  places_ = locations_;
  places_.insert(places_.end(), drawers_.begin(), drawers_.end());
  places_.push_back("gripper");
  places_.push_back("floor");
  for (const auto& o : scene.objects()) categories.insert(o.category);
  families_ = {
      skills::family::kFind,       skills::family::kGoTo,        skills::family::kPick, skills::family::kPutDown,
      skills::family::kOpenDrawer, skills::family::kCloseDrawer, skills::family::kDone, "other"};
  categories_ = with_other(categories);
  shapes_ = {"box", "cylinder", "sphere", "other"};
  kinds_ = with_other(kinds);
}

int FeatureLayout::global_size() const {
  // location (+ none), holding, held category, held size, drawers, base pose, crowd here
  return static_cast<int>(locations_.size()) + 1 + 1 + static_cast<int>(categories_.size()) + 3 +
         static_cast<int>(drawers_.size()) + 4 + 1;
}

int FeatureLayout::object_size() const {
  // present, place, at the robot's location, in the world, pose in the arm's frame, reach,
  // edge distances, clutter count and gap, in an open drawer
  return 1 + static_cast<int>(places_.size()) + 1 + 1 + 3 + 1 + 2 + 2 + 1;
}

int FeatureLayout::goal_size() const {
  // family, has object, category, shape, size, mass, has location, location kind
  return static_cast<int>(families_.size()) + 1 + static_cast<int>(categories_.size()) +
         static_cast<int>(shapes_.size()) + 3 + 1 + 1 + static_cast<int>(kinds_.size());
}

std::string FeatureLayout::describe() const {
  std::ostringstream out;
  auto list = [&](const char* name, const std::vector<std::string>& v) {
    out << name << "=[";
    for (std::size_t i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
    out << "];";
  };
  out << "saycan-affordance-features/1;state=" << state_size() << ";goal=" << goal_size() << ";";
  list("locations", locations_);
  list("drawers", drawers_);
  list("places", places_);
  list("families", families_);
  list("categories", categories_);
  list("shapes", shapes_);
  list("kinds", kinds_);
  return out.str();
}

std::optional<std::string> FeatureLayout::object_of(const skills::GoalDescriptor& goal) {
  if (goal.object) return goal.object->name;
  return std::nullopt;
}

std::vector<float> FeatureLayout::state(sim::Kitchen& kitchen, const std::optional<std::string>& object) const {
  Eigen::MatrixXf rows;
  states(kitchen, {object}, rows);
  return std::vector<float>(rows.data(), rows.data() + rows.size());
}

void FeatureLayout::states(sim::Kitchen& kitchen, const std::vector<std::optional<std::string>>& objects,
                           Eigen::MatrixXf& out) const {
  // What every row shares is computed once: the whole state, the arm's pose, every place.
  std::vector<float> g;
  g.reserve(static_cast<std::size_t>(global_size()));
  const auto here = kitchen.robot_location();
  auto locations = locations_;
  locations.push_back("none");
  one_hot(g, locations, here.value_or("none"));
  const auto& held = kitchen.sim().held();
  g.push_back(held ? 1.0f : 0.0f);
  const auto& scene_objects = kitchen.scene().objects();
  std::vector<std::string> places(scene_objects.size());
  const sim::SceneObject* held_object = nullptr;
  int crowd = 0;
  for (std::size_t i = 0; i < scene_objects.size(); ++i) {
    places[i] = kitchen.place_of(scene_objects[i].name);
    held_object = held && scene_objects[i].name == *held ? &scene_objects[i] : held_object;
    crowd += here && places[i] == *here ? 1 : 0;
  }
  if (held_object != nullptr) {
    one_hot(g, categories_, held_object->category);
    const auto a = skills::attributes_of(*held_object);
    for (int i = 0; i < 3; ++i) g.push_back(static_cast<float>(a.size[i] * 5.0));
  } else {
    g.insert(g.end(), categories_.size() + 3, 0.0f);
  }
  for (const auto& d : drawers_) g.push_back(kitchen.drawer_open(d) ? 1.0f : 0.0f);
  const auto& base = kitchen.sim().state().base;
  g.push_back(static_cast<float>((base.x - floor_min_.x()) / (floor_max_.x() - floor_min_.x())));
  g.push_back(static_cast<float>((base.y - floor_min_.y()) / (floor_max_.y() - floor_min_.y())));
  g.push_back(static_cast<float>(std::cos(base.theta)));
  g.push_back(static_cast<float>(std::sin(base.theta)));
  g.push_back(static_cast<float>(crowd) / 8.0f);

  auto& world = kitchen.world();
  world.pose(kitchen.sim().state());
  const Eigen::Isometry3d to_arm = world.link_poses_world()[kitchen.robot().arm->base_link()].inverse();
  std::vector<std::optional<Eigen::Vector3d>> positions(scene_objects.size());
  for (std::size_t i = 0; i < scene_objects.size(); ++i) {
    if (world.has_obstacle(scene_objects[i].name) || held == scene_objects[i].name)
      positions[i] = kitchen.object_pose(scene_objects[i].name).translation();
  }

  out.setZero(static_cast<Eigen::Index>(objects.size()), state_size());
  for (std::size_t row = 0; row < objects.size(); ++row) {
    std::vector<float> f = g;
    std::size_t index = scene_objects.size();
    for (std::size_t i = 0; i < scene_objects.size(); ++i)
      index = objects[row] && scene_objects[i].name == *objects[row] ? i : index;
    if (index == scene_objects.size()) {
      f.resize(static_cast<std::size_t>(state_size()), 0.0f);  // a skill on no object: the whole state alone
    } else {
      f.push_back(1.0f);
      const std::string& place = places[index];
      one_hot(f, places_, place);
      std::string place_location = place;
      for (const auto& d : kitchen.scene().drawers()) place_location = d.name == place ? d.location : place_location;
      f.push_back(here && place_location == *here ? 1.0f : 0.0f);
      f.push_back(positions[index] ? 1.0f : 0.0f);
      if (positions[index]) {
        const Eigen::Vector3d p = *positions[index];
        const Eigen::Vector3d rel = to_arm * p;  // forward, left, up from the arm's base
        f.push_back(static_cast<float>(rel.x()));
        f.push_back(static_cast<float>(rel.y()));
        f.push_back(static_cast<float>(rel.z()));
        f.push_back(static_cast<float>(rel.head<2>().norm()));
        // How far in from the front and the back of the surface it stands.
        const sim::Location* loc = nullptr;
        for (const auto& l : kitchen.scene().locations()) loc = l.name == place ? &l : loc;
        if (loc != nullptr && loc->surface) {
          const Eigen::Vector2d facing(std::cos(loc->nav.theta), std::sin(loc->nav.theta));
          const Eigen::Vector2d nav(loc->nav.x, loc->nav.y);
          double lo = 1e9, hi = -1e9;
          const auto& s = *loc->surface;
          for (const Eigen::Vector2d& c :
               {s.min, s.max, Eigen::Vector2d(s.min.x(), s.max.y()), Eigen::Vector2d(s.max.x(), s.min.y())}) {
            lo = std::min(lo, (c - nav).dot(facing));
            hi = std::max(hi, (c - nav).dot(facing));
          }
          const double depth = (p.head<2>() - nav).dot(facing);
          f.push_back(static_cast<float>(depth - lo));
          f.push_back(static_cast<float>(hi - depth));
        } else {
          f.push_back(0.0f);
          f.push_back(0.0f);
        }
        int near = 0;
        double gap = 0.5;
        for (std::size_t other = 0; other < scene_objects.size(); ++other) {
          if (other == index || !positions[other] || places[other] == "gripper") continue;
          const double d = (*positions[other] - p).head<2>().norm();
          near += d < kClutterRadius ? 1 : 0;
          gap = std::min(gap, d);
        }
        f.push_back(static_cast<float>(near) / 3.0f);
        f.push_back(static_cast<float>(gap));
      } else {
        f.insert(f.end(), 8, 0.0f);
      }
      bool open_drawer = false;
      for (const auto& d : drawers_) open_drawer = open_drawer || (place == d && kitchen.drawer_open(d));
      f.push_back(open_drawer ? 1.0f : 0.0f);
    }
    out.row(static_cast<Eigen::Index>(row)) = Eigen::Map<const Eigen::RowVectorXf>(f.data(), state_size());
  }
}

std::vector<float> FeatureLayout::goal(const skills::GoalDescriptor& goal) const {
  std::vector<float> f;
  f.reserve(static_cast<std::size_t>(goal_size()));
  one_hot(f, families_, goal.family);
  f.push_back(goal.object ? 1.0f : 0.0f);
  if (goal.object) {
    one_hot(f, categories_, goal.object->category);
    one_hot(f, shapes_, goal.object->shape);
    for (int i = 0; i < 3; ++i) f.push_back(static_cast<float>(goal.object->size[i] * 5.0));
    f.push_back(static_cast<float>(goal.object->mass * 2.0));
  } else {
    f.insert(f.end(), categories_.size() + shapes_.size() + 4, 0.0f);
  }
  f.push_back(goal.location ? 1.0f : 0.0f);
  if (goal.location) {
    one_hot(f, kinds_, goal.location->kind);
  } else {
    f.insert(f.end(), kinds_.size(), 0.0f);
  }
  return f;
}

}  // namespace saycan::affordance
