// What must hold of the final symbolic state for a benchmark instruction to count as done, in
// the form of docs/architecture.md:
//
//   {"at": ["apple", "user"]}   {"robot_at": "table"}   {"holding": "apple"}   {"holding": null}
//   {"drawer": "open"}   {"some": {"category": "snack", "at": "user"}}
//   {"count": {"category": "drink", "at": "trash can", "min": 2}}   {"all": [P, ...]}
//   {"any": [P, ...]}   {"not": P}
//
// Every name is checked against the scene when the predicate is read, so that a misspelt
// object in a hand-written benchmark is an error naming its field, not an instruction that
// nothing can pass.
#pragma once

#include "sim/json_reader.hpp"
#include "sim/scene.hpp"
#include "sim/symbolic_state.hpp"

#include <memory>
#include <set>
#include <string>

namespace saycan::planner {

class SuccessPredicate {
 public:
  // Throws BenchmarkError "<json's path>: <what>", e.g.
  // "bench.jsonl:12: success.all[1].at[0]: unknown object 'aple' (objects: coke can, ...)".
  static SuccessPredicate parse(const sim::JsonReader& json, const sim::Scene& scene);

  bool holds(const sim::SymbolicState& state) const;

  // The objects whose place can decide it: those it names, those of the categories it names,
  // and all of them where it asks that the gripper hold something.
  const std::set<std::string>& objects() const { return objects_; }

  struct Node;

 private:
  SuccessPredicate() = default;  // only parse() makes one

  std::shared_ptr<const Node> root_;
  std::set<std::string> objects_;
};

}  // namespace saycan::planner
