#include "planner/step_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace saycan::planner {
namespace {

constexpr int kBarWidth = 10;

std::string padded(const std::string& text, std::size_t width) {
  const std::size_t shown = display_width(text);
  return text + std::string(width > shown ? width - shown : 0, ' ');
}

std::string number(double value, const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string trimmed(std::string text) {
  text.erase(text.find_last_not_of(' ') + 1);
  return text;
}

std::string cell(double value) { return number(value, "%.3f") + " " + bar(value, kBarWidth); }

std::string combined_heading(Mode mode) {
  switch (mode) {
    case Mode::saycan: return "p_LM × V";
    case Mode::no_affordance: return "p_LM (chooses)";
    case Mode::affordance_only: return "V (chooses)";
  }
  return "combined";
}

}  // namespace

std::size_t display_width(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string bar(double value, int width) {
  static const char* const kEighths[] = {"", "▏", "▎", "▍", "▌", "▋", "▊", "▉"};
  const int eighths = static_cast<int>(std::lround(std::clamp(value, 0.0, 1.0) * width * 8));
  std::string out;
  for (int i = 0; i < eighths / 8; ++i) out += "█";
  out += kEighths[eighths % 8];
  const int cells = eighths / 8 + (eighths % 8 != 0 ? 1 : 0);
  return out + std::string(static_cast<std::size_t>(width - cells), ' ');
}

std::string step_text(const StepRecord& step, Mode mode, std::size_t top) {
  std::string out = "step " + std::to_string(step.index) + "  " + step.chosen + ": ";
  out += step.ok ? "ok, " + number(step.duration_s, "%.1f") + " s"
                 : "failed after " + number(step.duration_s, "%.1f") + " s: " + step.reason;
  out += " (decided in " + number(step.decision_ms, "%.1f") + " ms)\n";

  std::size_t skill_width = 5;
  for (const auto& r : step.rows) skill_width = std::max(skill_width, display_width(r.skill));
  const std::size_t rank_width = std::to_string(step.rows.size()).size();
  const std::string column_gap = "  ";
  const std::size_t cell_width = 6 + kBarWidth;
  out += "     " + std::string(rank_width - 1, ' ') + "#  " + padded("skill", skill_width) + column_gap +
         padded("p_LM", cell_width) + column_gap + padded("V", cell_width) + column_gap + combined_heading(mode) + "\n";
  const auto ranked = by_rank(step.rows);
  const std::size_t shown = top == 0 ? ranked.size() : std::min(top, ranked.size());
  for (std::size_t k = 0; k < shown; ++k) {
    const ScoreRow& r = *ranked[k];
    const std::string rank = std::to_string(r.rank);
    out += std::string(r.skill == step.chosen ? "  ▶ " : "    ") + std::string(rank_width - rank.size() + 1, ' ') +
           rank + "  " + padded(r.skill, skill_width) + column_gap + cell(r.lm) + column_gap + cell(r.affordance) +
           column_gap + (r.excluded ? "excluded (chosen too often in a row)" : trimmed(cell(r.combined))) +
           (r.failures > 0 ? "  " + failure_note(r) : "") + "\n";
  }
  if (shown < ranked.size())
    out += "     " + std::string(rank_width + 2, ' ') + "... " + std::to_string(ranked.size() - shown) + " more\n";
  return out;
}

}  // namespace saycan::planner
