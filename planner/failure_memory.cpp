#include "planner/failure_memory.hpp"

#include <algorithm>
#include <stdexcept>

namespace saycan::planner {
namespace {

auto same(const sim::SymbolicState& state, const std::string& skill) {
  return [s = &state, k = &skill](const auto& entry) { return entry.skill == *k && entry.state == *s; };
}

}  // namespace

double value_after_failures(double predicted, int failures) {
  if (failures < 0) throw std::invalid_argument("a skill cannot have failed " + std::to_string(failures) + " times");
  if (failures >= kFailuresToRuleOut) return 0.0;
  return predicted / (1.0 + failures);
}

void FailureMemory::record(const sim::SymbolicState& state, const std::string& skill) {
  const auto it = std::find_if(entries_.begin(), entries_.end(), same(state, skill));
  if (it != entries_.end()) {
    ++it->failures;
  } else {
    entries_.push_back({state, skill, 1});
  }
}

int FailureMemory::failures(const sim::SymbolicState& state, const std::string& skill) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(), same(state, skill));
  return it == entries_.end() ? 0 : it->failures;
}

}  // namespace saycan::planner
