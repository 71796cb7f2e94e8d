#include "cli/cli.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

namespace saycan::cli {

namespace {

// " (did you mean --robot-id?)" for --robot where only --robot-id is declared, else nothing.
std::string near_names(const std::string& name, const Options& declared) {
  std::string near;
  for (const auto& o : declared) {
    if (o.name.rfind(name + "-", 0) == 0) near += (near.empty() ? "" : ", ") + ("--" + o.name);
  }
  return near.empty() ? "" : " (did you mean " + near + "?)";
}

}  // namespace

Args::Args(const std::vector<std::string>& words, const Options& declared) {
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w == "--") {
      positional_.insert(positional_.end(), words.begin() + static_cast<long>(i) + 1, words.end());
      break;
    }
    if (w.rfind("--", 0) != 0 || w.size() == 2) {
      positional_.push_back(w);
      continue;
    }
    std::string name = w.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const auto option = std::find_if(declared.begin(), declared.end(), [&](const Option& o) { return o.name == name; });
    if (option == declared.end()) throw UsageError("unknown option --" + name + near_names(name, declared));
    if (option->value.empty()) {
      if (inline_value) throw UsageError("option --" + name + " takes no value");
      flags_.insert(name);
    } else {
      if (!inline_value && i + 1 >= words.size()) throw UsageError("option --" + name + " needs a value");
      values_[name].push_back(inline_value ? *inline_value : words[++i]);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::string Args::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

long long Args::integer_or(const std::string& name, long long fallback, long long min, long long max) const {
  const auto v = value(name);
  if (!v) return fallback;
  long long out = 0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc() || end != v->data() + v->size() || out < min || out > max) {
    throw UsageError("option --" + name + " expects a whole number from " + std::to_string(min) + " to " +
                     std::to_string(max) + ", got '" + *v + "'");
  }
  return out;
}

double Args::number_or(const std::string& name, double fallback, double min, double max) const {
  const auto v = value(name);
  if (!v) return fallback;
  double out = 0.0;
  const auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc() || end != v->data() + v->size() || !(out >= min && out <= max)) {
    std::ostringstream range;
    range << min << " to " << max;  // 0.01, not std::to_string's 0.010000
    throw UsageError("option --" + name + " expects a number from " + range.str() + ", got '" + *v + "'");
  }
  return out;
}

std::vector<std::string> Args::list(const std::string& name) const {
  std::vector<std::string> out;
  std::stringstream in(value_or(name, ""));
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::set<std::string> Args::names(const std::string& name) const {
  const auto items = list(name);
  return {items.begin(), items.end()};
}

}  // namespace saycan::cli
