#include "sim/robot_model.hpp"

#include "base/utf8.hpp"
#include "sim/error.hpp"
#include "sim/regular_file.hpp"
#include "sim/xml_depth.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <numbers>
#include <set>
#include <sstream>

namespace saycan::sim {
namespace {

// urdfdom reports what is wrong through console_bridge and returns null; this handler keeps
// those messages so that the exception can carry them instead of stderr noise. It also keeps
// whether any was an error: urdfdom ignores a link that fails to parse part way (a collision
// with a malformed mesh scale, a broken visual before the collisions) and returns the model
// with that link's collision geometry silently missing.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) saw_error = true;
  }
  std::string messages;
  bool saw_error = false;
};

// Restores the previous handler however the parse ends, so that a throw from inside urdfdom
// does not leave console_bridge pointing at a handler that no longer exists.
class HandlerScope {
 public:
  explicit HandlerScope(console_bridge::OutputHandler* handler) { console_bridge::useOutputHandler(handler); }
  ~HandlerScope() { console_bridge::restorePreviousOutputHandler(); }
  HandlerScope(const HandlerScope&) = delete;
  HandlerScope& operator=(const HandlerScope&) = delete;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

std::filesystem::path resolve_mesh(const std::string& uri, const std::filesystem::path& base_dir) {
  const std::string file_scheme = "file://";
  const std::string package_scheme = "package://";
  if (uri.rfind(file_scheme, 0) == 0) return uri.substr(file_scheme.size());
  if (uri.rfind(package_scheme, 0) == 0) {
    // package://NAME/rest: NAME is the URDF's folder or one above it when so named (a package's
    // urdf/ and meshes/ folders), else a folder NAME in an entry of ROS_PACKAGE_PATH, beside
    // the URDF's folder or beside one of its ancestors.
    const std::string rest = uri.substr(package_scheme.size());
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    std::vector<std::filesystem::path> roots;
    if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
      std::stringstream paths(env);
      for (std::string p; std::getline(paths, p, ':');) roots.emplace_back(p);
    }
    // A URDF named without a folder ("robot.urdf") has an empty base_dir, which absolute()
    // refuses with an exception; it means the working directory.
    std::error_code absolute_error;
    auto start = std::filesystem::absolute(base_dir.empty() ? std::filesystem::path(".") : base_dir, absolute_error);
    if (absolute_error) start.clear();
    start = start.lexically_normal();
    if (!start.has_filename()) start = start.parent_path();  // "dir/." normalises to "dir/"
    for (auto dir = start; !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == package) return dir / inside;
      roots.push_back(dir);
      if (dir == dir.parent_path()) break;
    }
    for (const auto& root : roots) {
      std::error_code ec;
      if (std::filesystem::exists(root / package / inside, ec)) return root / package / inside;
    }
    return base_dir / inside;
  }
  const std::filesystem::path p(uri);
  return p.is_absolute() ? p : base_dir / p;
}

PlacedShape convert_collision(const urdf::Collision& c, const std::string& link,
                              const std::filesystem::path& base_dir) {
  const std::string where = "link '" + link + "' collision" + (c.name.empty() ? "" : " '" + c.name + "'");
  if (!c.geometry) throw SimError(where + " has no geometry");
  PlacedShape placed;
  placed.origin = to_isometry(c.origin);
  try {
    switch (c.geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c.geometry);
        placed.shape = Shape::box({b.dim.x, b.dim.y, b.dim.z});
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
        placed.shape = Shape::cylinder(cy.radius, cy.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        placed.shape = Shape::sphere(static_cast<const urdf::Sphere&>(*c.geometry).radius);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
        const std::string resolved = resolve_mesh(m.filename, base_dir).string();
        try {
          placed.shape = Shape::mesh(resolved, {m.scale.x, m.scale.y, m.scale.z});
        } catch (const SimError& e) {
          // A package:// URI that was not found resolves to a guess; the URI is what to fix.
          if (resolved == m.filename) throw;
          throw SimError("mesh '" + m.filename + "': " + e.what());
        }
        break;
      }
      default: throw SimError("unsupported geometry type");
    }
  } catch (const SimError& e) {
    throw SimError(where + ": " + e.what());
  }
  return placed;
}

// urdfdom fails on a tree without a root, or one whose link has two parents, while it holds a
// loop of shared pointers it never frees: both are refused here, before it reads the file.
void check_one_root(const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (robot == nullptr) return;  // urdfdom says what is wrong with it
  std::map<std::string, std::string> parent_joint;
  for (const auto* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const auto* child = j->FirstChildElement("child");
    const char* link = child != nullptr ? child->Attribute("link") : nullptr;
    if (link == nullptr) continue;
    const std::string joint = j->Attribute("name") != nullptr ? j->Attribute("name") : "";
    if (const auto [it, first] = parent_joint.emplace(link, joint); !first) {
      throw SimError("not a valid URDF: link '" + std::string(link) + "' is the child of two joints, '" + it->second +
                     "' and '" + joint + "'");
    }
  }
  std::set<std::string> links;
  for (const auto* l = robot->FirstChildElement("link"); l != nullptr; l = l->NextSiblingElement("link")) {
    if (const char* name = l->Attribute("name")) links.insert(name);
  }
  if (!links.empty() && std::ranges::all_of(links, [&](const std::string& l) { return parent_joint.contains(l); })) {
    throw SimError("not a valid URDF: no root link, every link is the child of a joint (a loop of joints)");
  }
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::filesystem::path& path) {
  std::string xml;
  try {
    xml = read_regular_file(path, kMaxUrdfBytes, "a URDF file");
  } catch (const FileReadError& e) {
    throw SimError("URDF file " + std::string(e.what()));
  }
  try {
    return from_urdf_string(xml, path.parent_path());
  } catch (const SimError& e) {
    throw SimError("URDF file '" + path.string() + "': " + e.what());
  }
}

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::filesystem::path& base_dir) {
  // TinyXML calls text without any element "document empty", which reads as if the file were.
  {
    std::string_view text(xml);
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) throw SimError("not a valid URDF: the document is empty");
    if (text[first] != '<') throw SimError("not a valid URDF: the document is not XML (it does not begin with '<')");
    if (const auto at = base::invalid_utf8_at(text); at != std::string_view::npos)
      throw SimError("not a valid URDF: byte " + std::to_string(at) + " is not valid UTF-8");
    if (xml_nesting_depth(text, kMaxUrdfDepth) > kMaxUrdfDepth) {
      throw SimError("not a valid URDF: elements nested more than " + std::to_string(kMaxUrdfDepth) +
                     " deep (the limit for URDF)");
    }
  }
  check_one_root(xml);
  urdf::ModelInterfaceSharedPtr urdf_model;
  // urdfdom's links own their children, so a loop of joints (refused below) is a loop of
  // shared pointers that would outlive the model; nothing reads the links after this function.
  struct LinkLoopBreaker {
    urdf::ModelInterfaceSharedPtr& model;
    ~LinkLoopBreaker() {
      if (!model) return;
      for (auto& [name, link] : model->links_) {
        if (link) link->child_links.clear();
      }
    }
  } loop_breaker{urdf_model};
  {
    static std::mutex parse_mutex;  // console_bridge's handler is process-wide
    std::lock_guard lock(parse_mutex);
    CapturingHandler handler;
    try {
      HandlerScope scope(&handler);
      urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      throw SimError(std::string("not a valid URDF: ") + e.what());
    }
    if (!urdf_model || handler.saw_error) {
      throw SimError("not a valid URDF: " +
                     (handler.messages.empty() ? std::string("parse failed") : handler.messages));
    }
  }

  RobotModel model;
  model.name_ = urdf_model->getName();
  std::map<std::string, int> link_ids;
  for (const auto& [name, link] : urdf_model->links_) {
    link_ids[name] = static_cast<int>(model.links_.size());
    Link l;
    l.name = name;
    for (const auto& c : link->collision_array) {
      if (c) l.collisions.push_back(convert_collision(*c, name, base_dir));
    }
    model.links_.push_back(std::move(l));
  }

  for (const auto& [name, j] : urdf_model->joints_) {
    Joint joint;
    joint.name = name;
    auto parent = link_ids.find(j->parent_link_name);
    auto child = link_ids.find(j->child_link_name);
    if (parent == link_ids.end())
      throw SimError("joint '" + name + "' names parent link '" + j->parent_link_name + "', which does not exist");
    if (child == link_ids.end())
      throw SimError("joint '" + name + "' names child link '" + j->child_link_name + "', which does not exist");
    joint.parent_link = parent->second;
    joint.child_link = child->second;
    joint.origin = to_isometry(j->parent_to_joint_origin_transform);
    switch (j->type) {
      case urdf::Joint::FIXED: joint.type = JointType::Fixed; break;
      case urdf::Joint::REVOLUTE: joint.type = JointType::Revolute; break;
      case urdf::Joint::CONTINUOUS: joint.type = JointType::Continuous; break;
      case urdf::Joint::PRISMATIC: joint.type = JointType::Prismatic; break;
      default:
        throw SimError("joint '" + name +
                       "' has a type this loader does not support (fixed, revolute, continuous, prismatic are)");
    }
    if (joint.moves()) {
      joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      if (joint.axis.norm() < 1e-9) throw SimError("joint '" + name + "' has a zero axis");
      joint.axis.normalize();
      if (joint.type == JointType::Continuous) {
        joint.lower = -std::numbers::pi;
        joint.upper = std::numbers::pi;
      } else {
        if (!j->limits) throw SimError("joint '" + name + "' has no <limit>");
        joint.lower = j->limits->lower;
        joint.upper = j->limits->upper;
        if (!(joint.lower <= joint.upper)) throw SimError("joint '" + name + "' has lower limit above upper limit");
      }
      // As written, so that a robot's profile check can refuse a 0 (also urdfdom's value for
      // none given), a negative or a NaN rather than have it become some default speed.
      joint.max_velocity = j->limits ? j->limits->velocity : 0.0;
    }
    model.links_[joint.child_link].parent_joint = static_cast<int>(model.joints_.size());
    model.links_[joint.parent_link].child_joints.push_back(static_cast<int>(model.joints_.size()));
    model.joints_.push_back(std::move(joint));
  }

  // check_one_root refused a link of two parents and a tree without a root, so a walk from the
  // root reaches every link at most once; the visited marks make sure of it.
  model.root_ = link_ids.at(urdf_model->getRoot()->name);
  std::vector<char> visited(model.links_.size(), 0);
  std::vector<int> stack{model.root_};
  visited[model.root_] = 1;
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    for (int j : model.links_[l].child_joints) {
      const int child = model.joints_[j].child_link;
      if (visited[child])
        throw SimError("the joints do not form a tree: link '" + model.links_[child].name + "' is reached twice");
      visited[child] = 1;
      model.fk_order_.push_back(j);
      stack.push_back(child);
    }
  }
  if (model.fk_order_.size() != model.joints_.size())
    throw SimError("the joints do not form a tree from the root link");

  for (int j = 0; j < static_cast<int>(model.joints_.size()); ++j) {
    auto& joint = model.joints_[j];
    const auto mimic = urdf_model->joints_.at(joint.name)->mimic;
    if (joint.moves() && mimic) {
      joint.mimic_of = model.find_joint(mimic->joint_name);
      if (joint.mimic_of < 0)
        throw SimError("joint '" + joint.name + "' mimics '" + mimic->joint_name + "', which does not exist");
      joint.mimic_multiplier = mimic->multiplier;
      joint.mimic_offset = mimic->offset;
    } else if (joint.moves()) {
      joint.variable = static_cast<int>(model.variable_joints_.size());
      model.variable_joints_.push_back(j);
    }
  }
  for (const auto& joint : model.joints_) {
    if (joint.mimic_of >= 0 && model.joints_[joint.mimic_of].variable < 0) {
      throw SimError("joint '" + joint.name + "' mimics '" + model.joints_[joint.mimic_of].name +
                     "', which is not an independent moving joint");
    }
  }
  return model;
}

int RobotModel::find_link(std::string_view name) const {
  for (int i = 0; i < static_cast<int>(links_.size()); ++i) {
    if (links_[i].name == name) return i;
  }
  return -1;
}

int RobotModel::find_joint(std::string_view name) const {
  for (int i = 0; i < static_cast<int>(joints_.size()); ++i) {
    if (joints_[i].name == name) return i;
  }
  return -1;
}

int RobotModel::link_index(std::string_view name) const {
  const int i = find_link(name);
  if (i < 0) throw SimError("robot '" + name_ + "' has no link '" + std::string(name) + "'");
  return i;
}

int RobotModel::joint_index(std::string_view name) const {
  const int i = find_joint(name);
  if (i < 0) throw SimError("robot '" + name_ + "' has no joint '" + std::string(name) + "'");
  return i;
}

Eigen::VectorXd RobotModel::neutral_positions() const {
  Eigen::VectorXd q(variable_count());
  for (int v = 0; v < variable_count(); ++v) {
    const Joint& j = joints_[variable_joints_[v]];
    q[v] = std::clamp(0.0, j.lower, j.upper);
  }
  return q;
}

double RobotModel::joint_value(int joint, const Eigen::VectorXd& q) const {
  const Joint& j = joints_[joint];
  if (j.variable >= 0) return q[j.variable];
  if (j.mimic_of >= 0) return j.mimic_multiplier * q[joints_[j.mimic_of].variable] + j.mimic_offset;
  return 0.0;
}

Eigen::Isometry3d RobotModel::joint_transform(int joint, double value) const {
  const Joint& j = joints_[joint];
  switch (j.type) {
    case JointType::Fixed: return j.origin;
    case JointType::Prismatic: return j.origin * Eigen::Translation3d(j.axis * value);
    case JointType::Revolute:
    case JointType::Continuous: return j.origin * Eigen::AngleAxisd(value, j.axis);
  }
  return j.origin;
}

void RobotModel::link_transforms(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const {
  // Eigen does not check indices in a release build: a short vector would be read past its end.
  if (q.size() != variable_count()) {
    throw SimError("robot '" + name_ + "' has " + std::to_string(variable_count()) +
                   " joint variables, got a vector of " + std::to_string(q.size()));
  }
  out.resize(links_.size());
  out[root_] = Eigen::Isometry3d::Identity();
  for (int j : fk_order_) {
    const Joint& joint = joints_[j];
    out[joint.child_link] = out[joint.parent_link] * joint_transform(j, joint_value(j, q));
  }
}

bool RobotModel::is_ancestor(int ancestor, int link) const {
  for (int l = link; l >= 0;) {
    if (l == ancestor) return true;
    const int pj = links_[l].parent_joint;
    l = pj < 0 ? -1 : joints_[pj].parent_link;
  }
  return false;
}

}  // namespace saycan::sim
