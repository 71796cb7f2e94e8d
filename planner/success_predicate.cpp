#include "planner/success_predicate.hpp"

#include "planner/benchmark_error.hpp"
#include "planner/scene_names.hpp"
#include "sim/error.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace saycan::planner {

struct SuccessPredicate::Node {
  enum class Kind { at, robot_at, holding, drawer, count, all, any, negation, did };
  Kind kind = Kind::all;
  std::vector<std::string> objects;   // at: one; count: the category's members
  std::optional<std::string> object;  // holding; none: nothing held
  std::string place;                  // at, robot_at, count
  std::string skill;                  // did: its text
  bool open = false;                  // drawer
  int min = 1;                        // count
  std::vector<Node> children;         // all, any, not
};

namespace {

using Node = SuccessPredicate::Node;

class Parser {
 public:
  Parser(const sim::Scene& scene, std::set<std::string>& objects, std::set<std::string>& skills)
      : names_(scene), objects_(objects), skills_(skills) {}

  Node node(const sim::JsonReader& j, bool negated, std::size_t depth = 1) {
    if (depth > kMaxPredicateDepth) {
      j.fail("predicates nested more than " + std::to_string(kMaxPredicateDepth) +
             " deep (the limit for a success predicate)");
    }
    if (!j.value().is_object() || j.value().size() != 1) {
      j.fail(
          "expected a predicate: an object with one key of at, robot_at, holding, drawer, some, count, all, any, not, "
          "did");
    }
    const std::string key = j.value().begin().key();
    const sim::JsonReader v = j.at(key);
    Node n;
    if (key == "at") {
      n.kind = Node::Kind::at;
      if (!v.value().is_array() || v.value().size() != 2) v.fail("expected [\"object\", \"place\"]");
      n.objects = {names_.object(v.at(0))};
      n.place = names_.place(v.at(1));
      objects_.insert(n.objects.front());
    } else if (key == "robot_at") {
      n.kind = Node::Kind::robot_at;
      n.place = names_.location(v);
    } else if (key == "holding") {
      n.kind = Node::Kind::holding;
      if (!v.value().is_null()) {
        n.object = names_.object(v);
        objects_.insert(*n.object);
      } else if (negated) {
        // Holding something, whatever it is.
        objects_.insert(names_.objects.begin(), names_.objects.end());
      }
    } else if (key == "drawer") {
      n.kind = Node::Kind::drawer;
      n.place = names_.drawer(v);
      n.open = SceneNames::drawer_open(v);
    } else if (key == "some" || key == "count") {
      n.kind = Node::Kind::count;
      const bool some = key == "some";
      if (some) v.require_object({"category", "at"});
      else v.require_object({"category", "at", "min"});
      n.objects = names_.category(v.at("category"));
      n.place = names_.place(v.at("at"));
      if (!some) {
        const sim::JsonReader min = v.at("min");
        if (!min.value().is_number_integer() || min.value().get<long long>() < 1)
          min.fail("expected a whole number of at least 1");
        if (min.value().get<long long>() > static_cast<long long>(n.objects.size())) {
          min.fail("the category has only " + std::to_string(n.objects.size()) + " objects (" +
                   SceneNames::listed(n.objects) + ")");
        }
        n.min = static_cast<int>(min.value().get<long long>());
      }
      objects_.insert(n.objects.begin(), n.objects.end());
    } else if (key == "all" || key == "any") {
      n.kind = key == "all" ? Node::Kind::all : Node::Kind::any;
      if (v.size() == 0) v.fail("expected a non-empty array of predicates");
      for (std::size_t i = 0; i < v.size(); ++i) n.children.push_back(node(v.at(i), negated, depth + 1));
    } else if (key == "not") {
      n.kind = Node::Kind::negation;
      n.children.push_back(node(v, !negated, depth + 1));
    } else if (key == "did") {
      n.kind = Node::Kind::did;
      if (!v.value().is_string() || v.string().find_first_not_of(' ') == std::string::npos)
        v.fail("expected a skill's text");
      n.skill = v.string();
      skills_.insert(n.skill);
    } else {
      j.fail("unknown predicate '" + key + "' (known: at, robot_at, holding, drawer, some, count, all, any, not, did)");
    }
    return n;
  }

 private:
  SceneNames names_;
  std::set<std::string>& objects_;
  std::set<std::string>& skills_;
};

std::optional<std::string> place_in(const sim::SymbolicState& state, const std::string& object) {
  const auto it = state.objects.find(object);
  if (it == state.objects.end()) return std::nullopt;
  return it->second;
}

bool evaluate(const Node& n, const sim::SymbolicState& s, const std::set<std::string>& did) {
  switch (n.kind) {
    case Node::Kind::at: return place_in(s, n.objects.front()) == n.place;
    case Node::Kind::robot_at: return s.robot_at == n.place;
    case Node::Kind::holding: return s.holding == n.object;
    case Node::Kind::drawer: {
      const auto it = s.drawers_open.find(n.place);
      return it != s.drawers_open.end() && it->second == n.open;
    }
    case Node::Kind::count:
      return std::count_if(n.objects.begin(), n.objects.end(),
                           [&](const std::string& o) { return place_in(s, o) == n.place; }) >= n.min;
    case Node::Kind::all:
      return std::all_of(n.children.begin(), n.children.end(), [&](const Node& c) { return evaluate(c, s, did); });
    case Node::Kind::any:
      return std::any_of(n.children.begin(), n.children.end(), [&](const Node& c) { return evaluate(c, s, did); });
    case Node::Kind::negation: return !evaluate(n.children.front(), s, did);
    case Node::Kind::did: return did.count(n.skill) > 0;
  }
  return false;
}

}  // namespace

SuccessPredicate SuccessPredicate::parse(const sim::JsonReader& json, const sim::Scene& scene) {
  SuccessPredicate p;
  try {
    p.root_ = std::make_shared<const Node>(Parser(scene, p.objects_, p.skills_).node(json, false));
  } catch (const sim::SimError& e) {
    throw BenchmarkError(e.what());
  }
  return p;
}

bool SuccessPredicate::holds(const sim::SymbolicState& state, const std::set<std::string>& did) const {
  return evaluate(*root_, state, did);
}

}  // namespace saycan::planner
