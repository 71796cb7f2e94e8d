#include "planner/run_html.hpp"

#include "planner/html_text.hpp"
#include "planner/kitchen_drawing.hpp"
#include "planner/score_bars.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace saycan::planner {
namespace {

std::string heat_colour(double value) {
  // Square root, so that the small scores of the runners-up still show.
  const double t = std::sqrt(std::clamp(value, 0.0, 1.0));
  const int r = static_cast<int>(std::lround(255 - t * (255 - 8))),
            g = static_cast<int>(std::lround(255 - t * (255 - 48))),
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
    out += "<tr><td class=\"name\">" + html_escaped(run.steps.front().rows[i].skill) + "</td>";
    for (const auto& step : run.steps) {
      const auto& r = step.rows[i];
      const bool chosen = r.skill == step.chosen;
      out += "<td style=\"background:" + heat_colour(r.combined) + "\"" + (chosen ? " class=\"chosen\"" : "") +
             " title=\"step " + std::to_string(step.index) + ": " + html_escaped(r.skill) + "  p_LM " + fixed(r.lm, 4) +
             "  V " + fixed(r.affordance, 4) + "  combined " + fixed(r.combined, 4) + "  rank " +
             std::to_string(r.rank) + (r.excluded ? " (excluded)" : "") +
             (r.failures > 0 ? " (" + failure_note(r) + ")" : "") + "\">" + (chosen ? (step.ok ? "●" : "✕") : "") +
             "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string state_list(const sim::SymbolicState& state) {
  std::string out = "<ul class=\"state\"><li>robot at: " + html_escaped(state.robot_at.value_or("between locations")) +
                    "</li><li>holding: " + html_escaped(state.holding.value_or("nothing")) + "</li>";
  for (const auto& [drawer, open] : state.drawers_open)
    out += "<li>" + html_escaped(drawer) + ": " + (open ? "open" : "closed") + "</li>";
  out += "<li>objects: ";
  bool first = true;
  for (const auto& [name, place] : state.objects) {
    out += (first ? "" : "; ") + html_escaped(name) + " — " + html_escaped(place);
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
table.heat td.chosen { outline: 2px solid #D55E00; outline-offset: -2px; }
)";

}  // namespace

std::string run_html(const RunResult& run, const sim::Scene& scene, const KitchenLayout& start) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
      "content=\"width=device-width\"><title>saycan: " +
      html_escaped(run.instruction) + "</title><style>" + kStyle + kScoreBarsStyle + "</style></head><body>\n";
  out += "<h1>“" + html_escaped(run.instruction) + "”</h1>\n<p>Mode " + html_escaped(mode_name(run.mode)) + ", " +
         std::to_string(run.steps.size()) + " steps, ended: " + html_escaped(end_name(run.end)) +
         (run.message.empty() ? "" : " — " + html_escaped(run.message)) + "</p>\n<p>Plan: ";
  for (const auto& step : run.steps) {
    out += std::to_string(step.index) + ". " + html_escaped(step.chosen) +
           (step.ok ? "" : " <strong>(failed)</strong>") + (&step == &run.steps.back() ? "" : ", ");
  }
  out += "</p>\n<h2>The kitchen from above, and the robot's path</h2>\n" + kitchen_drawing(scene, start, run);
  out +=
      "<p class=\"meta\">Objects as they stood at the start (hover for names); the dashed line joins where the base "
      "stood after each step.</p>\n";
  out += "<h2>Final state</h2>\n" + state_list(run.final_state);
  out +=
      "<h2>Combined scores, every skill over the steps</h2>\n<p class=\"meta\">Darker is higher; ● marks the chosen "
      "skill, ✕ one that "
      "failed; hover a cell for its numbers.</p>\n" +
      heat_map(run);
  out += "<h2>Score tables</h2>\n";
  for (const auto& step : run.steps) out += score_bars(step);
  return out + "</body></html>\n";
}

}  // namespace saycan::planner
