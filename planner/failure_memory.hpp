// What a run has seen fail, and what that does to the value of trying again. The value
// function predicts V from the state alone; once a skill has failed from a state and left it
// as it was, V is no longer a prediction but evidence against it. Taken as the mean of a Beta
// prior of strength 1 around V (V successes, 1 - V failures), n failures make it V / (1 + n):
// halved after one. After two the skill is ruled out from that state (0), so a run tries an
// identical failing skill from an unchanged state at most twice. A skill that refused (its
// precondition does not hold, see Execution::refuse) is ruled out from that state at once:
// nothing about it is uncertain, and trying it again would only refuse again.
#pragma once

#include "sim/symbolic_state.hpp"

#include <string>
#include <vector>

namespace saycan::planner {

inline constexpr int kFailuresToRuleOut = 2;

// V after `failures` observed failures from the same state; throws std::invalid_argument
// when `failures` is negative.
double value_after_failures(double predicted, int failures);

// Per exact symbolic state (robot place, held object, drawers, object places), how many times
// each skill failed from it and left it unchanged since the robot last did something that
// succeeded. A failure that changed the state (the base stopped between places, an object fell
// elsewhere) says nothing about the state it left, so it is not counted; a step that succeeded
// moved the base, the arm or an object, so what failed before it failed from another state,
// even where the symbolic state reads the same (finding an object again after two slipped
// grasps drives up to it anew), and it is forgotten. A refusal is not: the symbolic state alone
// decided it, so it holds for as long as that state does, whatever succeeded in between.
class FailureMemory {
 public:
  void record(const sim::SymbolicState& state, const std::string& skill, bool refused = false);
  void forget();  // the failures; the refusals stay
  int failures(const sim::SymbolicState& state, const std::string& skill) const;
  bool refused(const sim::SymbolicState& state, const std::string& skill) const;

 private:
  struct Entry {
    sim::SymbolicState state;
    std::string skill;
    int failures = 0;
    bool refused = false;
  };
  const Entry* find(const sim::SymbolicState& state, const std::string& skill) const;
  std::vector<Entry> entries_;  // a run fails at most once a step: a scan is enough
};

}  // namespace saycan::planner
