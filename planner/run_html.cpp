#include "planner/run_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace saycan::planner {
namespace {

constexpr double kDrawingWidthPx = 720.0;

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string fixed(double value, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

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
std::string footprint(const Frame& f, const sim::Shape& shape, const Eigen::Isometry3d& pose, const std::string& style) {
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
  return "<circle cx=\"" + fixed(f.x(c.x()), 1) + "\" cy=\"" + fixed(f.y(c.y()), 1) + "\" r=\"" + fixed(r * f.scale, 1) + "\" " + style + "/>";
}

std::string category_colour(const std::string& category) {
  static const std::map<std::string, std::string> colours = {
      {"drink", "#1f77b4"}, {"fruit", "#2ca02c"}, {"snack", "#ff7f0e"}, {"cleaning", "#9467bd"}};
  const auto it = colours.find(category);
  return it == colours.end() ? "#7f7f7f" : it->second;
}

std::string robot_marker(const Frame& f, const sim::BasePose& pose, const std::string& colour, const std::string& title) {
  const Eigen::Vector2d c(pose.x, pose.y), u(std::cos(pose.theta), std::sin(pose.theta)), v(-u.y(), u.x());
  const std::string points = f.point(c + 0.28 * u) + " " + f.point(c - 0.18 * u + 0.2 * v) + " " + f.point(c - 0.18 * u - 0.2 * v);
  return "<polygon points=\"" + points + "\" fill=\"" + colour + "\" stroke=\"#222\"><title>" + escaped(title) + "</title></polygon>";
}

std::string kitchen_drawing(const RunResult& run, sim::Kitchen& kitchen) {
  const auto& scene = kitchen.scene();
  Frame f{scene.floor_min(), scene.floor_max(), kDrawingWidthPx / (scene.floor_max().x() - scene.floor_min().x())};
  const double height = (f.max.y() - f.min.y()) * f.scale;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(kDrawingWidthPx, 0) + "\" height=\"" + fixed(height, 0) +
                    "\" viewBox=\"-10 -10 " + fixed(kDrawingWidthPx + 20, 0) + " " + fixed(height + 20, 0) + "\">\n";
  svg += "<rect x=\"0\" y=\"0\" width=\"" + fixed(kDrawingWidthPx, 0) + "\" height=\"" + fixed(height, 0) + "\" fill=\"#fafaf5\" stroke=\"#999\"/>\n";
  for (const auto& furniture : scene.furniture()) {
    svg += "<g><title>" + escaped(furniture.name) + "</title>";
    for (const auto& s : furniture.shapes) svg += footprint(f, s.shape, s.origin, "fill=\"#d9cbb3\" stroke=\"#8c7a5b\"");
    svg += "</g>\n";
  }
  for (const auto& d : scene.drawers()) {
    const Eigen::Isometry3d slide = d.pose(kitchen.drawer_opening(d.name));
    svg += "<g><title>" + escaped(d.name) + (kitchen.drawer_open(d.name) ? " (open)" : " (closed)") + "</title>";
    for (const auto& s : d.shapes) svg += footprint(f, s.shape, slide * s.origin, "fill=\"#b9a27c\" stroke=\"#6b5a3c\" fill-opacity=\"0.8\"");
    svg += "</g>\n";
  }
  for (const auto& loc : scene.locations()) {
    const Eigen::Vector2d label = loc.surface ? Eigen::Vector2d(0.5 * (loc.surface->min + loc.surface->max))
                                  : loc.release ? Eigen::Vector2d(loc.release->head<2>())
                                                : Eigen::Vector2d(loc.nav.x, loc.nav.y);
    svg += "<text x=\"" + fixed(f.x(label.x()), 1) + "\" y=\"" + fixed(f.y(label.y()) + 4, 1) +
           "\" text-anchor=\"middle\" font-size=\"13\" fill=\"#333\">" + escaped(loc.name) + "</text>\n";
    svg += "<circle cx=\"" + fixed(f.x(loc.nav.x), 1) + "\" cy=\"" + fixed(f.y(loc.nav.y), 1) +
           "\" r=\"3\" fill=\"none\" stroke=\"#888\"><title>where the robot stands at the " + escaped(loc.name) + "</title></circle>\n";
  }
  for (const auto& o : scene.objects()) {
    const std::string place = kitchen.place_of(o.name);
    if (place == "user" || place == "trash can") continue;  // out of the world: listed in the state below
    const Eigen::Vector2d c = kitchen.object_pose(o.name).translation().head<2>();
    svg += "<circle cx=\"" + fixed(f.x(c.x()), 1) + "\" cy=\"" + fixed(f.y(c.y()), 1) + "\" r=\"5\" fill=\"" + category_colour(o.category) +
           "\" stroke=\"#fff\"><title>" + escaped(o.name + " (" + o.category + ", " + place + ")") + "</title></circle>\n";
  }
  // The path through the base's pose after each step; steps that did not move it share a stop.
  struct Stop {
    sim::BasePose pose;
    std::string steps;
  };
  std::vector<Stop> stops{{run.start, ""}};
  for (const auto& step : run.steps) {
    const auto& last = stops.back().pose;
    if (std::hypot(step.base.x - last.x, step.base.y - last.y) >= 0.05) stops.push_back({step.base, ""});
    stops.back().steps += (stops.back().steps.empty() ? "" : ",") + std::to_string(step.index);
  }
  std::string points;
  for (const auto& stop : stops) points += f.point({stop.pose.x, stop.pose.y}) + " ";
  svg += "<polyline points=\"" + points + "\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2.5\" stroke-dasharray=\"6 4\"/>\n";
  svg += robot_marker(f, run.start, "#ffffff", "the robot at the start") + "\n";
  if (!run.steps.empty()) svg += robot_marker(f, run.steps.back().base, "#d62728", "the robot at the end") + "\n";
  for (std::size_t i = 0; i < stops.size(); ++i) {
    std::string label = i == 0 ? "start" : "";
    if (!stops[i].steps.empty()) label += (label.empty() ? "step " : ", step ") + stops[i].steps;
    svg += "<text x=\"" + fixed(f.x(stops[i].pose.x) + 12, 1) + "\" y=\"" + fixed(f.y(stops[i].pose.y) - 10, 1) +
           "\" font-size=\"12\" font-weight=\"bold\" fill=\"#d62728\">" + escaped(label) + "</text>\n";
  }
  return svg + "</svg>\n";
}

std::string heat_colour(double value) {
  // Square root, so that the small scores of the runners-up still show.
  const double t = std::sqrt(std::clamp(value, 0.0, 1.0));
  const int r = static_cast<int>(std::lround(255 - t * (255 - 8))), g = static_cast<int>(std::lround(255 - t * (255 - 48))),
            b = static_cast<int>(std::lround(255 - t * (255 - 107)));
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", r, g, b);
  return buffer;
}

std::string heat_map(const RunResult& run) {
  if (run.steps.empty()) return "<p>No step was taken.</p>\n";
  std::string out = "<table class=\"heat\"><tr><th>skill</th>";
  for (const auto& step : run.steps) out += "<th>" + std::to_string(step.index) + "</th>";
  out += "</tr>\n";
  for (std::size_t i = 0; i < run.steps.front().rows.size(); ++i) {
    out += "<tr><td class=\"name\">" + escaped(run.steps.front().rows[i].skill) + "</td>";
    for (const auto& step : run.steps) {
      const auto& r = step.rows[i];
      const bool chosen = r.skill == step.chosen;
      out += "<td style=\"background:" + heat_colour(r.combined) + "\"" + (chosen ? " class=\"chosen\"" : "") + " title=\"step " +
             std::to_string(step.index) + ": " + escaped(r.skill) + "  p_LM " + fixed(r.lm, 4) + "  V " + fixed(r.affordance, 4) +
             "  combined " + fixed(r.combined, 4) + "  rank " + std::to_string(r.rank) + (r.excluded ? " (excluded)" : "") +
             (r.failures > 0 ? " (" + failure_note(r) + ")" : "") + "\">" +
             (chosen ? (step.ok ? "●" : "✕") : "") + "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string bar_cell(double value) {
  return "<td class=\"num\">" + fixed(value, 3) + "</td><td class=\"bar\"><div style=\"width:" + fixed(100.0 * std::clamp(value, 0.0, 1.0), 1) +
         "%\"></div></td>";
}

std::string step_table(const StepRecord& step) {
  std::string out = "<h3>Step " + std::to_string(step.index) + ": " + escaped(step.chosen) + " — " +
                    (step.ok ? "ok" : "failed: " + escaped(step.reason)) + "</h3>\n<p class=\"meta\">" + fixed(step.duration_s, 1) +
                    " s simulated, decided in " + fixed(step.decision_ms, 1) + " ms</p>\n";
  out += "<table class=\"scores\"><tr><th>#</th><th>skill</th><th colspan=\"2\">p_LM</th><th colspan=\"2\">V</th><th colspan=\"2\">combined</th></tr>\n";
  for (const ScoreRow* r : by_rank(step.rows)) {
    out += std::string("<tr") + (r->skill == step.chosen ? " class=\"chosen\"" : "") + "><td>" + std::to_string(r->rank) + "</td><td>" +
           escaped(r->skill) + (r->excluded ? " <em>(excluded: chosen too often in a row)</em>" : "") +
           (r->failures > 0 ? " <em>(" + failure_note(*r) + ")</em>" : "") + "</td>" + bar_cell(r->lm) +
           bar_cell(r->affordance) + bar_cell(r->combined) + "</tr>\n";
  }
  return out + "</table>\n";
}

std::string state_list(const sim::SymbolicState& state) {
  std::string out = "<ul class=\"state\"><li>robot at: " + escaped(state.robot_at.value_or("between locations")) + "</li><li>holding: " +
                    escaped(state.holding.value_or("nothing")) + "</li>";
  for (const auto& [drawer, open] : state.drawers_open) out += "<li>" + escaped(drawer) + ": " + (open ? "open" : "closed") + "</li>";
  out += "<li>objects: ";
  bool first = true;
  for (const auto& [name, place] : state.objects) {
    out += (first ? "" : "; ") + escaped(name) + " — " + escaped(place);
    first = false;
  }
  return out + "</li></ul>\n";
}

constexpr const char* kStyle = R"(
body { font-family: system-ui, sans-serif; margin: 2em; color: #222; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 2em; } h3 { font-size: 1em; margin-bottom: 0.2em; }
.meta { color: #666; margin-top: 0; }
table { border-collapse: collapse; font-size: 12px; }
table.heat td { width: 28px; height: 14px; text-align: center; border: 1px solid #eee; }
table.heat td.name { width: auto; text-align: left; padding-right: 8px; border: none; white-space: nowrap; }
table.heat td.chosen { outline: 2px solid #d62728; outline-offset: -2px; }
table.scores td, table.scores th { padding: 1px 6px; text-align: left; }
table.scores td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.scores td.bar { width: 90px; } table.scores td.bar div { height: 9px; background: #08306b; }
table.scores tr.chosen { background: #fde0dd; font-weight: bold; }
)";

}  // namespace

std::string run_html(const RunResult& run, sim::Kitchen& start) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>saycan: " + escaped(run.instruction) +
                    "</title><style>" + kStyle + "</style></head><body>\n";
  out += "<h1>“" + escaped(run.instruction) + "”</h1>\n<p>Mode " + escaped(mode_name(run.mode)) + ", " + std::to_string(run.steps.size()) +
         " steps, ended: " + escaped(end_name(run.end)) + (run.message.empty() ? "" : " — " + escaped(run.message)) + "</p>\n<p>Plan: ";
  for (const auto& step : run.steps) {
    out += std::to_string(step.index) + ". " + escaped(step.chosen) + (step.ok ? "" : " <strong>(failed)</strong>") +
           (&step == &run.steps.back() ? "" : ", ");
  }
  out += "</p>\n<h2>The kitchen from above, and the robot's path</h2>\n" + kitchen_drawing(run, start);
  out += "<p class=\"meta\">Objects as they stood at the start (hover for names); the dashed line joins where the base stood after each step.</p>\n";
  out += "<h2>Final state</h2>\n" + state_list(run.final_state);
  out += "<h2>Combined scores, every skill over the steps</h2>\n<p class=\"meta\">Darker is higher; ● marks the chosen skill, ✕ one that "
         "failed; hover a cell for its numbers.</p>\n" + heat_map(run);
  out += "<h2>Score tables</h2>\n";
  for (const auto& step : run.steps) out += step_table(step);
  return out + "</body></html>\n";
}

}  // namespace saycan::planner
