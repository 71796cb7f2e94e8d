#include "planner/score_bars.hpp"

#include "planner/html_text.hpp"

#include <algorithm>

namespace saycan::planner {
namespace {

std::string bar_cell(double value) {
  // The number carries the value; the bar beside it is only for the eye.
  return "<td class=\"num\">" + fixed(value, 3) + "</td><td class=\"bar\" aria-hidden=\"true\"><div style=\"width:" +
         fixed(100.0 * std::clamp(value, 0.0, 1.0), 1) + "%\"></div></td>";
}

}  // namespace

const char* const kScoreBarsStyle = R"(
table.scores { border-collapse: collapse; font-size: 12px; }
table.scores td, table.scores th { padding: 1px 6px; text-align: left; }
table.scores td:first-child, table.scores td.skill { white-space: nowrap; }
table.scores td.num { text-align: right; font-variant-numeric: tabular-nums; }
table.scores td.bar { width: 90px; min-width: 60px; } table.scores td.bar div { height: 9px; background: #0072B2; }
table.scores tr.chosen { background: #F0E442; font-weight: bold; }
)";

std::string score_bars(const StepRecord& step) {
  std::string out = "<h3>Step " + std::to_string(step.index) + ": " + html_escaped(step.chosen) + " — " +
                    (step.ok ? "ok" : "failed: " + html_escaped(step.reason)) + "</h3>\n<p class=\"meta\">" +
                    fixed(step.duration_s, 1) + " s simulated, decided in " + fixed(step.decision_ms, 1) + " ms</p>\n";
  out += "<table class=\"scores\" data-step=\"" + std::to_string(step.index) +
         "\"><tr><th>#</th><th>skill</th><th colspan=\"2\">p_LM</th><th colspan=\"2\">V</th><th "
         "colspan=\"2\">combined</th></tr>\n";
  for (const ScoreRow* r : by_rank(step.rows)) {
    const bool chosen = r->skill == step.chosen;
    out += std::string("<tr") + (chosen ? " class=\"chosen\"" : "") + "><td>" + (chosen ? "▶ " : "") +
           std::to_string(r->rank) + "</td><td class=\"skill\">" + html_escaped(r->skill) +
           (r->excluded ? " <em>(excluded: chosen too often in a row)</em>" : "") +
           (r->failures > 0 ? " <em>(" + failure_note(*r) + ")</em>" : "") + "</td>" + bar_cell(r->lm) +
           bar_cell(r->affordance) + bar_cell(r->combined) + "</tr>\n";
  }
  return out + "</table>\n";
}

}  // namespace saycan::planner
