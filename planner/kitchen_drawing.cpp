#include "planner/kitchen_drawing.hpp"

#include "planner/html_text.hpp"

#include <cmath>

namespace saycan::planner {
namespace {

constexpr double kDrawingWidthPx = 720.0;
// Okabe and Ito's palette, told apart with every common colour-vision deficiency.
constexpr const char* kPathColour = "#D55E00";

// The drawing's frame: metres on the floor to pixels, y pointing up as in the world.
struct Frame {
  Eigen::Vector2d min, max;
  double scale;
  double x(double wx) const { return (wx - min.x()) * scale; }
  double y(double wy) const { return (max.y() - wy) * scale; }
  std::string point(const Eigen::Vector2d& p) const { return fixed(x(p.x()), 1) + "," + fixed(y(p.y()), 1); }
};

double yaw_of(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

// A shape's footprint seen from above.
std::string footprint(const Frame& f, const sim::Shape& shape, const Eigen::Isometry3d& pose,
                      const std::string& style) {
  const Eigen::Vector2d c = pose.translation().head<2>();
  if (shape.kind == sim::Shape::Kind::Box) {
    const double a = yaw_of(pose);
    const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
    const double hx = 0.5 * shape.dimensions.x(), hy = 0.5 * shape.dimensions.y();
    std::string points;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      points += f.point(c + sx * hx * u + sy * hy * v) + " ";
    }
    return "<polygon points=\"" + points + "\" " + style + "/>";
  }
  const double r = shape.kind == sim::Shape::Kind::Mesh ? shape.bounding_radius : shape.dimensions.x();
  return "<circle cx=\"" + fixed(f.x(c.x()), 1) + "\" cy=\"" + fixed(f.y(c.y()), 1) + "\" r=\"" +
         fixed(r * f.scale, 1) + "\" " + style + "/>";
}

std::string category_colour(const std::string& category) {
  static const std::map<std::string, std::string> colours = {
      {"drink", "#0072B2"}, {"fruit", "#009E73"}, {"snack", "#E69F00"}, {"cleaning", "#CC79A7"}};
  const auto it = colours.find(category);
  return it == colours.end() ? "#000000" : it->second;
}

std::string robot_marker(const Frame& f, const sim::BasePose& pose, const std::string& colour,
                         const std::string& title) {
  const Eigen::Vector2d c(pose.x, pose.y), u(std::cos(pose.theta), std::sin(pose.theta)), v(-u.y(), u.x());
  const std::string points =
      f.point(c + 0.28 * u) + " " + f.point(c - 0.18 * u + 0.2 * v) + " " + f.point(c - 0.18 * u - 0.2 * v);
  return "<polygon class=\"robot\" points=\"" + points + "\" fill=\"" + colour + "\" stroke=\"#222\"><title>" +
         html_escaped(title) + "</title></polygon>";
}

std::string path_through(const Frame& f, const RunResult& run) {
  // Steps that did not move the base share a stop.
  struct Stop {
    sim::BasePose pose;
    std::string steps;
  };
  std::vector<Stop> stops{{run.start, ""}};
  for (const auto& step : run.steps) {
    const auto& last = stops.back().pose;
    if (std::hypot(step.base.x - last.x, step.base.y - last.y) >= 0.05) stops.push_back({step.base, ""});
    auto& steps = stops.back().steps;
    if (!steps.empty()) steps += ',';
    steps += std::to_string(step.index);
  }
  std::string points;
  for (const auto& stop : stops) points += f.point({stop.pose.x, stop.pose.y}) + " ";
  std::string svg = "<polyline points=\"" + points + "\" fill=\"none\" stroke=\"" + kPathColour +
                    "\" stroke-width=\"2.5\" stroke-dasharray=\"6 4\"/>\n";
  svg += robot_marker(f, run.start, "#ffffff", "the robot at the start") + "\n";
  if (!run.steps.empty())
    svg += robot_marker(f, run.steps.back().base, kPathColour,
                        "the robot after step " + std::to_string(run.steps.back().index)) +
           "\n";
  for (std::size_t i = 0; i < stops.size(); ++i) {
    std::string label = i == 0 ? "start" : "";
    if (!stops[i].steps.empty()) label += (label.empty() ? "step " : ", step ") + stops[i].steps;
    svg += "<text x=\"" + fixed(f.x(stops[i].pose.x) + 12, 1) + "\" y=\"" + fixed(f.y(stops[i].pose.y) - 10, 1) +
           "\" font-size=\"12\" font-weight=\"bold\" fill=\"" + kPathColour + "\">" + html_escaped(label) + "</text>\n";
  }
  return svg;
}

}  // namespace

KitchenLayout layout_of(sim::Kitchen& kitchen) {
  KitchenLayout layout;
  for (const auto& d : kitchen.scene().drawers()) layout.drawer_openings[d.name] = kitchen.drawer_opening(d.name);
  for (const auto& o : kitchen.scene().objects()) {
    const std::string place = kitchen.place_of(o.name);
    if (place == "user" || place == "trash can") continue;
    layout.objects.push_back({o.name, o.category, place, kitchen.object_pose(o.name).translation().head<2>()});
  }
  return layout;
}

std::string kitchen_drawing(const sim::Scene& scene, const KitchenLayout& layout, const RunResult& run) {
  Frame f{scene.floor_min(), scene.floor_max(), kDrawingWidthPx / (scene.floor_max().x() - scene.floor_min().x())};
  const double height = (f.max.y() - f.min.y()) * f.scale;
  // Scaled to its box by the viewBox, so that a narrow screen shows it whole.
  std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"kitchen\" role=\"img\" aria-label=\"the kitchen from above\" "
      "viewBox=\"-10 -10 " +
      fixed(kDrawingWidthPx + 20, 0) + " " + fixed(height + 20, 0) + "\" width=\"" + fixed(kDrawingWidthPx, 0) +
      "\">\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"" + fixed(kDrawingWidthPx, 0) + "\" height=\"" + fixed(height, 0) +
         "\" fill=\"#fafaf5\" stroke=\"#999\"/>\n";
  for (const auto& furniture : scene.furniture()) {
    svg += "<g><title>" + html_escaped(furniture.name) + "</title>";
    for (const auto& s : furniture.shapes)
      svg += footprint(f, s.shape, s.origin, "fill=\"#d9cbb3\" stroke=\"#8c7a5b\"");
    svg += "</g>\n";
  }
  for (const auto& d : scene.drawers()) {
    const auto it = layout.drawer_openings.find(d.name);
    const double opening = it == layout.drawer_openings.end() ? 0.0 : it->second;
    const Eigen::Isometry3d slide = d.pose(opening);
    svg += "<g><title>" + html_escaped(d.name) + (opening > 0.5 * d.travel ? " (open)" : " (closed)") + "</title>";
    for (const auto& s : d.shapes)
      svg += footprint(f, s.shape, slide * s.origin, "fill=\"#b9a27c\" stroke=\"#6b5a3c\" fill-opacity=\"0.8\"");
    svg += "</g>\n";
  }
  for (const auto& loc : scene.locations()) {
    const Eigen::Vector2d label = loc.surface   ? Eigen::Vector2d(0.5 * (loc.surface->min + loc.surface->max))
                                  : loc.release ? Eigen::Vector2d(loc.release->head<2>())
                                                : Eigen::Vector2d(loc.nav.x, loc.nav.y);
    svg += "<text x=\"" + fixed(f.x(label.x()), 1) + "\" y=\"" + fixed(f.y(label.y()) + 4, 1) +
           "\" text-anchor=\"middle\" font-size=\"13\" fill=\"#333\">" + html_escaped(loc.name) + "</text>\n";
    svg += "<circle cx=\"" + fixed(f.x(loc.nav.x), 1) + "\" cy=\"" + fixed(f.y(loc.nav.y), 1) +
           "\" r=\"3\" fill=\"none\" stroke=\"#888\"><title>where the robot stands at the " + html_escaped(loc.name) +
           "</title></circle>\n";
  }
  for (const auto& o : layout.objects) {
    svg += "<circle class=\"object\" cx=\"" + fixed(f.x(o.xy.x()), 1) + "\" cy=\"" + fixed(f.y(o.xy.y()), 1) +
           "\" r=\"5\" fill=\"" + category_colour(o.category) + "\" stroke=\"#fff\"><title>" +
           html_escaped(o.name + " (" + o.category + ", " + o.place + ")") + "</title></circle>\n";
  }
  return svg + path_through(f, run) + "</svg>\n";
}

}  // namespace saycan::planner
