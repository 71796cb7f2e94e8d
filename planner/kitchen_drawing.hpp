// The kitchen seen from above as an SVG drawing: the furniture, the drawers as open or
// closed, the objects, the locations, and the robot's path through a run. The report of
// `saycan run --html` and the dashboard's live view both draw with it.
#pragma once

#include "planner/run_result.hpp"
#include "sim/kitchen.hpp"
#include "sim/scene.hpp"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace saycan::planner {

// Where the movable things of a scene stand: what the drawing shows besides the furniture.
struct KitchenLayout {
  struct Object {
    std::string name, category, place;
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  };
  std::map<std::string, double> drawer_openings;  // by drawer, 0 closed
  std::vector<Object> objects;                    // those in the world (not handed over or thrown away)
};

// The layout of a kitchen as it stands.
KitchenLayout layout_of(sim::Kitchen& kitchen);

// The drawing: `layout` over `scene`, and the path of `run` from its start through the base's
// pose after each step (the robot drawn where the last step left it).
std::string kitchen_drawing(const sim::Scene& scene, const KitchenLayout& layout, const RunResult& run);

}  // namespace saycan::planner
