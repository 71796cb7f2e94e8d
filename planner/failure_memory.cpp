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

void FailureMemory::record(const sim::SymbolicState& state, const std::string& skill, bool refused) {
  const auto it = std::find_if(entries_.begin(), entries_.end(), same(state, skill));
  if (it != entries_.end()) {
    ++it->failures;
    it->refused = it->refused || refused;
  } else {
    entries_.push_back({state, skill, 1, refused});
  }
}

void FailureMemory::forget() {
  std::erase_if(entries_, [](const Entry& entry) { return !entry.refused; });
}

const FailureMemory::Entry* FailureMemory::find(const sim::SymbolicState& state, const std::string& skill) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(), same(state, skill));
  return it == entries_.end() ? nullptr : &*it;
}

int FailureMemory::failures(const sim::SymbolicState& state, const std::string& skill) const {
  const Entry* entry = find(state, skill);
  return entry == nullptr ? 0 : entry->failures;
}

bool FailureMemory::refused(const sim::SymbolicState& state, const std::string& skill) const {
  const Entry* entry = find(state, skill);
  return entry != nullptr && entry->refused;
}

}  // namespace saycan::planner
