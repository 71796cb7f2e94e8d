// What must hold of the final symbolic state for a benchmark instruction to count as done, in
// the form of docs/architecture.md:
//
//   {"at": ["apple", "user"]}   {"robot_at": "table"}   {"holding": "apple"}   {"holding": null}
//   {"drawer": "open"}   {"some": {"category": "snack", "at": "user"}}
//   {"count": {"category": "drink", "at": "trash can", "min": 2}}   {"all": [P, ...]}
//   {"any": [P, ...]}   {"not": P}   {"did": "wave to the user"}
//
// `did` holds when the run's skill of that text succeeded: for skills whose effect the
// symbolic state does not show (waving, wiping, sweeping), the run itself is what can be
// judged. A plan judged by ideal effects did the skills whose ideal effect was possible where
// they were taken; an executed run, the skills that succeeded.
//
// Every name is checked against the scene when the predicate is read, so that a misspelt
// object in a hand-written benchmark is an error naming its field, not an instruction that
// nothing can pass.
#pragma once

#include "sim/json_reader.hpp"
#include "sim/scene.hpp"
#include "sim/symbolic_state.hpp"

#include <cstddef>
#include <memory>
#include <set>
#include <string>

namespace saycan::planner {

// all, any and not nest at most this deep: parsing and judging a predicate recurse once per
// level, and no instruction needs more than a few.
inline constexpr std::size_t kMaxPredicateDepth = 32;

class SuccessPredicate {
 public:
  // Throws BenchmarkError "<json's path>: <what>", e.g.
  // "bench.jsonl:12: success.all[1].at[0]: unknown object 'aple' (objects: coke can, ...)".
  static SuccessPredicate parse(const sim::JsonReader& json, const sim::Scene& scene);

  // `did`: the texts of the skills that succeeded in the run.
  bool holds(const sim::SymbolicState& state, const std::set<std::string>& did = {}) const;

  // The objects whose place can decide it: those it names, those of the categories it names,
  // and all of them where it asks that the gripper hold something.
  const std::set<std::string>& objects() const { return objects_; }
  // The skill texts its `did`s name; the scene does not know skills, so whoever has the skill
  // registry checks them (check_skills in benchmark_file.hpp).
  const std::set<std::string>& skills() const { return skills_; }

  struct Node;

 private:
  SuccessPredicate() = default;  // only parse() makes one

  std::shared_ptr<const Node> root_;
  std::set<std::string> objects_;
  std::set<std::string> skills_;
};

}  // namespace saycan::planner
