#include "cli/figure_floors.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace saycan::cli {
namespace {

// The dotted keys of every number in `figures`, in its order; arrays (lists of failures,
// misses) hold no figures.
void number_keys(const nlohmann::json& figures, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [name, value] : figures.items()) {
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (value.is_object()) number_keys(value, key, out);
    else if (value.is_number()) out.push_back(key);
  }
}

// The member `key` names, walking objects at each dot; null when there is none.
const nlohmann::json* find_figure(const nlohmann::json& figures, const std::string& key) {
  const nlohmann::json* at = &figures;
  std::stringstream parts(key);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!at->is_object() || !at->contains(part)) return nullptr;
    at = &(*at)[part];
  }
  return at;
}

std::optional<double> finite_number(std::string_view text) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::string number_text(double x) {
  std::ostringstream out;
  out << x;  // 0.909774, not std::to_string's fixed six decimals
  return out.str();
}

}  // namespace

Option min_option(std::string_view example) {
  return {kMinOption, "KEY=VALUE",
          "exit 1 when the figure KEY of --json (nested members joined by dots, e.g. " + std::string(example) +
              ") is below VALUE; repeatable"};
}

FigureFloors::FigureFloors(const Args& args) {
  for (const auto& given : args.values(kMinOption)) {
    const auto eq = given.find('=');
    const auto min = eq == std::string::npos ? std::nullopt : finite_number(std::string_view(given).substr(eq + 1));
    if (eq == 0 || !min) throw UsageError("option --min expects KEY=NUMBER, got '" + given + "'");
    floors_.push_back({given.substr(0, eq), *min});
  }
}

void FigureFloors::check(const nlohmann::json& figures) const {
  std::string short_of;
  for (const auto& floor : floors_) {
    const auto* figure = find_figure(figures, floor.key);
    if (figure == nullptr || !(figure->is_number() || figure->is_null())) {
      std::vector<std::string> keys;
      number_keys(figures, "", keys);
      std::string known;
      for (const auto& k : keys) known += (known.empty() ? "" : ", ") + k;
      throw UsageError("option --min: no figure '" + floor.key + "'; the figures are " + known);
    }
    std::string why;
    if (figure->is_null()) {
      why = floor.key + " was not measured, its floor is " + number_text(floor.min);
    } else if (const double value = figure->get<double>(); !(value >= floor.min)) {
      why = floor.key + " is " + number_text(value) + ", below its floor " + number_text(floor.min);
    }
    if (!why.empty()) short_of += (short_of.empty() ? "" : "; ") + why;
  }
  if (!short_of.empty()) throw std::runtime_error(short_of);
}

}  // namespace saycan::cli
