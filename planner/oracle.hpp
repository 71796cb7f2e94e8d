// The correct plans for an instruction, found by breadth-first search over the symbolic state
// with every skill's ideal effect (Skill::apply_ideal): what plan success is measured against,
// the answers of teacher-forced LM evaluation, and the proof that a benchmark instruction can
// be done at all.
//
// The search moves only what the goal is about (the objects it names, those of the skills its
// `did`s name, all of them for a named skill without an object): skills acting on another
// object, and steps that would move one, are left out (under ideal effects they never shorten
// a plan), which keeps a search over 53 skills to milliseconds.
#pragma once

#include "planner/success_predicate.hpp"
#include "sim/symbolic_state.hpp"
#include "skills/skill_registry.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace saycan::planner {

struct OracleOptions {
  int max_length = 16;  // skills before "done"
  std::size_t max_states = 2'000'000;
};

struct OracleAnswer {
  // Skills before "done" on a shortest plan; 0 when the goal holds already.
  int length = 0;
  // Every correct next skill, in registry order: the first step of every shortest plan, where
  // a "find X" counts only when picking X up is correct right after it (finding is for picking
  // up; driving to where X lies for another reason is "go to"), and even where the robot
  // already stands at X (finding what it is about to pick up is harmless, and what SayCan's
  // plans do). "done" alone when the goal holds.
  std::vector<std::string> next;
  // One plan, ending with "done", in SayCan's habit: each pick follows a find of its object.
  // Its steps are each among `next` where they are taken, so it has `length` steps plus at
  // most one find per pick, plus "done".
  std::vector<std::string> plan;
};

class Oracle {
 public:
  // The registry must have "done"; throws std::out_of_range otherwise.
  explicit Oracle(const skills::SkillRegistry& registry, OracleOptions options = {});

  // Nullopt when no plan of at most max_length skills reaches the goal (or finding out would
  // take more than max_states states).
  std::optional<OracleAnswer> solve(const sim::SymbolicState& state, const SuccessPredicate& goal) const;

 private:
  const skills::SkillRegistry& registry_;
  OracleOptions options_;
};

}  // namespace saycan::planner
