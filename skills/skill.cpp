#include "skills/skill.hpp"

namespace saycan::skills {

ObjectAttributes attributes_of(const sim::SceneObject& object) {
  ObjectAttributes a;
  a.name = object.name;
  a.category = object.category;
  const auto& d = object.shape.dimensions;
  switch (object.shape.kind) {
    case sim::Shape::Kind::Box:
      a.shape = "box";
      a.size = d;
      break;
    case sim::Shape::Kind::Cylinder:
      a.shape = "cylinder";
      a.size = {2 * d.x(), 2 * d.x(), d.y()};
      break;
    case sim::Shape::Kind::Sphere:
      a.shape = "sphere";
      a.size = Eigen::Vector3d::Constant(2 * d.x());
      break;
    case sim::Shape::Kind::Mesh:
      a.shape = "mesh";
      a.size = Eigen::Vector3d::Constant(2 * object.shape.bounding_radius);
      break;
  }
  a.mass = object.mass;
  return a;
}

LocationAttributes attributes_of(const sim::Location& location) { return {location.name, location.kind}; }

}  // namespace saycan::skills
