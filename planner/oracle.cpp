#include "planner/oracle.hpp"

#include "skills/skill_family.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace saycan::planner {
namespace {

// A symbolic state as a few bytes, for hashing: where the robot is, what it holds, each
// object's place, each drawer's state. Places are numbered as they are met.
class StateCodec {
 public:
  explicit StateCodec(const sim::SymbolicState& start) : start_(start) {
    if (start.objects.size() >= kNowhere) throw std::length_error("the oracle cannot tell more than 254 objects apart");
    for (const auto& entry : start.objects) {
      object_index_[entry.first] = static_cast<std::uint8_t>(objects_.size());
      objects_.push_back(entry.first);
    }
  }

  std::size_t object_byte(const std::string& object) const { return 2 + object_index_.at(object); }
  const std::vector<std::string>& objects() const { return objects_; }

  std::string encode(const sim::SymbolicState& s) {
    std::string key(2 + objects_.size() + s.drawers_open.size(), '\0');
    key[0] = static_cast<char>(s.robot_at ? place(*s.robot_at) + 1 : 0);
    key[1] = static_cast<char>(s.holding ? object_index_.at(*s.holding) + 1 : 0);
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      const auto it = s.objects.find(objects_[i]);
      key[2 + i] = static_cast<char>(it == s.objects.end() ? kNowhere : place(it->second));
    }
    std::size_t i = 2 + objects_.size();
    for (const auto& entry : s.drawers_open) key[i++] = entry.second ? 1 : 0;
    return key;
  }

  void decode(const std::string& key, sim::SymbolicState& s) const {
    if (s.objects.size() != objects_.size() || s.drawers_open.size() != start_.drawers_open.size()) s = start_;
    const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(key[i]); };
    s.robot_at = byte(0) ? std::optional(places_[byte(0) - 1]) : std::nullopt;
    s.holding = byte(1) ? std::optional(objects_[byte(1) - 1]) : std::nullopt;
    std::size_t i = 2;
    for (auto& entry : s.objects) {
      entry.second = byte(i) == kNowhere ? "" : places_[byte(i)];
      ++i;
    }
    for (auto& entry : s.drawers_open) entry.second = byte(i++) != 0;
  }

 private:
  static constexpr std::uint8_t kNowhere = 255;

  std::uint8_t place(const std::string& name) {
    const auto [it, fresh] = place_index_.emplace(name, static_cast<std::uint8_t>(places_.size()));
    if (fresh) {
      if (places_.size() == kNowhere) throw std::length_error("the oracle cannot tell more than 254 places apart");
      places_.push_back(name);
    }
    return it->second;
  }

  sim::SymbolicState start_;
  std::vector<std::string> objects_;
  std::map<std::string, std::uint8_t> object_index_;
  std::vector<std::string> places_;
  std::map<std::string, std::uint8_t> place_index_;
};

const std::string* object_of(const skills::Skill& skill) {
  return skill.goal().object ? &skill.goal().object->name : nullptr;
}

bool picks_up(const skills::Skill& skill, const std::string& object) {
  return skill.family() == skills::family::kPick && object_of(skill) && *object_of(skill) == object;
}

// Breadth-first search from one state to the shallowest goal states, remembering every edge
// into each state from the level before it, so that all best plans can be read back: the
// shortest, and among those the ones with the fewest pick-ups (a grasp is what fails most).
class Search {
 public:
  Search(const skills::SkillRegistry& registry, const OracleOptions& options, const sim::SymbolicState& start,
         const SuccessPredicate& goal)
      : codec_(start), scratch_(start), goal_(goal), options_(options) {
    std::set<std::string> relevant = goal.objects();
    if (start.holding) relevant.insert(*start.holding);
    // A skill the goal names may need its own object in hand, or, when its goal names none (wiping
    // needs the sponge), any object.
    for (const auto& entry : registry.entries()) {
      if (!goal.skills().count(entry.skill->text())) continue;
      if (object_of(*entry.skill)) relevant.insert(*object_of(*entry.skill));
      else relevant.insert(codec_.objects().begin(), codec_.objects().end());
    }
    for (const auto& entry : registry.entries()) {
      const std::string* object = object_of(*entry.skill);
      if (!object || relevant.count(*object)) skills_.push_back(entry.skill.get());
    }
    did_.assign(goal.skills().begin(), goal.skills().end());
    for (const auto& object : codec_.objects()) {
      if (!relevant.count(object)) fixed_bytes_.push_back(codec_.object_byte(object));
    }
    const std::string start_key = codec_.encode(start);
    state_bytes_ = start_key.size();
    const auto root = ids_.emplace(start_key + std::string(did_.size(), '\0'), 0).first;
    keys_.push_back(&root->first);
    depth_.push_back(0);
    into_.emplace_back();
  }

  // Expands level by level until one holds a goal state; false when none is within reach.
  bool run() {
    std::vector<int> level{0};
    std::vector<int> goals;
    if (holds(0)) goals.push_back(0);
    for (int depth = 0; goals.empty(); ++depth) {
      if (depth == options_.max_length || level.empty()) return false;
      std::vector<int> next;
      for (const int id : level) {
        for (std::size_t k = 0; k < skills_.size(); ++k) {
          const auto child = successor(id, k);
          if (!child || *child == *keys_[id]) continue;
          const auto [it, fresh] = ids_.emplace(*child, static_cast<int>(keys_.size()));
          if (fresh) {
            if (keys_.size() >= options_.max_states) return false;
            keys_.push_back(&it->first);
            depth_.push_back(depth + 1);
            into_.emplace_back();
            next.push_back(it->second);
          }
          if (depth_[it->second] == depth + 1) into_[it->second].push_back({id, k});
        }
      }
      for (const int id : next) {
        if (holds(id)) goals.push_back(id);
      }
      level = std::move(next);
    }
    length_ = depth_[goals.front()];
    // Back from the goals, a level at a time: the fewest pick-ups from each state to a goal
    // along shortest plans; states on none keep kNone.
    picks_to_goal_.assign(keys_.size(), kNone);
    for (const int g : goals) picks_to_goal_[g] = 0;
    for (std::vector<int> here = goals; !here.empty();) {
      std::vector<int> before;
      for (const int id : here) {
        for (const Edge& e : into_[id]) {
          if (picks_to_goal_[e.from] == kNone) before.push_back(e.from);
          picks_to_goal_[e.from] = std::min(picks_to_goal_[e.from], cost(e.skill) + picks_to_goal_[id]);
        }
      }
      here = std::move(before);
    }
    return true;
  }

  int length() const { return length_; }

  struct Step {
    std::size_t skill;  // index into skills_
    int to;             // the state it leads to; the same state for a find that does not move
  };

  // The correct next skills at a state on a best plan, in registry order. Finding is for
  // picking up: a find counts when the gripper is empty and its object is picked up before
  // the robot moves on (or when being where the object lies is the goal), not when it only
  // drives to where the object lies for another reason ("find a coke can" to reach the trash
  // can it was thrown into). A find where the robot already is counts just before the pick.
  std::vector<Step> next(int id) {
    std::vector<Step> steps;
    for (std::size_t k = 0; k < skills_.size(); ++k) {
      const auto child = successor(id, k);
      if (!child) continue;
      const std::string* found = skills_[k]->family() == skills::family::kFind ? object_of(*skills_[k]) : nullptr;
      if (*child == *keys_[id]) {
        if (found && picks_now(id, *found)) steps.push_back({k, id});
        continue;
      }
      const auto to = onward(id, k, *child);
      if (to && (!found || is_goal(*to) || (!holding(id) && picks_before_moving(*to, *found))))
        steps.push_back({k, *to});
    }
    return steps;
  }

  bool is_goal(int id) const { return depth_[id] == length_ && picks_to_goal_[id] == 0; }
  char robot_at(int id) const { return (*keys_[id])[0]; }
  bool holding(int id) const { return (*keys_[id])[1] != 0; }
  const skills::Skill& skill(std::size_t k) const { return *skills_[k]; }

 private:
  static constexpr int kNone = std::numeric_limits<int>::max() / 2;

  struct Edge {
    int from;
    std::size_t skill;
  };

  int cost(std::size_t k) const { return skills_[k]->family() == skills::family::kPick ? 1 : 0; }

  // The state `child`, reached from state id by skill k, when that is a step of a best plan.
  std::optional<int> onward(int id, std::size_t k, const std::string& child) const {
    const auto it = ids_.find(child);
    if (it == ids_.end()) return std::nullopt;
    const int to = it->second;
    if (depth_[to] != depth_[id] + 1 || picks_to_goal_[to] == kNone ||
        cost(k) + picks_to_goal_[to] != picks_to_goal_[id])
      return std::nullopt;
    return to;
  }

  bool picks_now(int id, const std::string& object) {
    for (std::size_t k = 0; k < skills_.size(); ++k) {
      if (!picks_up(*skills_[k], object)) continue;
      const auto child = successor(id, k);
      if (child && onward(id, k, *child)) return true;
    }
    return false;
  }

  // Whether a best plan from state id picks `object` up while the robot stays where it is.
  bool picks_before_moving(int id, const std::string& object) {
    for (std::size_t k = 0; k < skills_.size(); ++k) {
      const auto child = successor(id, k);
      const auto to = child ? onward(id, k, *child) : std::nullopt;
      if (!to || robot_at(*to) != robot_at(id)) continue;
      if (picks_up(*skills_[k], object) || picks_before_moving(*to, object)) return true;
    }
    return false;
  }

  bool holds(int id) {
    codec_.decode(*keys_[id], scratch_);
    std::set<std::string> did;
    for (std::size_t j = 0; j < did_.size(); ++j) {
      if ((*keys_[id])[state_bytes_ + j]) did.insert(did_[j]);
    }
    return goal_.holds(scratch_, did);
  }

  // The state skill k leads to from state id, unless it is impossible there or moves an
  // object the goal is not about.
  std::optional<std::string> successor(int id, std::size_t k) {
    codec_.decode(*keys_[id], scratch_);
    if (!skills_[k]->apply_ideal(scratch_)) return std::nullopt;
    std::string child = codec_.encode(scratch_) + keys_[id]->substr(state_bytes_);
    if (const auto it = std::find(did_.begin(), did_.end(), skills_[k]->text()); it != did_.end())
      child[state_bytes_ + (it - did_.begin())] = 1;
    for (const std::size_t b : fixed_bytes_) {
      if (child[b] != (*keys_[id])[b]) return std::nullopt;
    }
    return child;
  }

  StateCodec codec_;
  sim::SymbolicState scratch_;
  const SuccessPredicate& goal_;
  const OracleOptions& options_;
  std::vector<const skills::Skill*> skills_;
  std::vector<std::size_t> fixed_bytes_;
  // A state's key is the codec's bytes, then one per skill the goal's `did`s name: done yet.
  std::vector<std::string> did_;
  std::size_t state_bytes_ = 0;
  std::unordered_map<std::string, int> ids_;
  std::vector<const std::string*> keys_;  // by id, into ids_
  std::vector<int> depth_;
  std::vector<std::vector<Edge>> into_;
  int length_ = 0;
  std::vector<int> picks_to_goal_;
};

}  // namespace

Oracle::Oracle(const skills::SkillRegistry& registry, OracleOptions options) : registry_(registry), options_(options) {
  registry_.at("done");
}

std::optional<OracleAnswer> Oracle::solve(const sim::SymbolicState& state, const SuccessPredicate& goal) const {
  Search search(registry_, options_, state, goal);
  if (!search.run()) return std::nullopt;
  OracleAnswer answer;
  answer.length = search.length();
  if (answer.length == 0) return OracleAnswer{0, {"done"}, {"done"}};
  for (const auto& step : search.next(0)) answer.next.push_back(search.skill(step.skill).text());

  // One plan: a find before each pick (one, until the robot moves on); otherwise what acts on
  // the object just acted on, then putting down what is held, then registry order.
  int id = 0;
  const skills::Skill* previous = nullptr;
  const std::string* found = nullptr;
  while (!search.is_goal(id)) {
    std::vector<Search::Step> steps = search.next(id);
    std::erase_if(steps, [&](const Search::Step& s) {
      return s.to == id && found && *object_of(search.skill(s.skill)) == *found;
    });
    const auto rank = [&](const Search::Step& s) {
      const skills::Skill& k = search.skill(s.skill);
      if (previous && object_of(*previous) && object_of(k) && *object_of(k) == *object_of(*previous)) return 0;
      return k.family() == skills::family::kPutDown ? 1 : 2;
    };
    const auto chosen =
        std::min_element(steps.begin(), steps.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
    previous = &search.skill(chosen->skill);
    if (previous->family() == skills::family::kFind) found = object_of(*previous);
    else if (search.robot_at(chosen->to) != search.robot_at(id)) found = nullptr;
    answer.plan.push_back(previous->text());
    id = chosen->to;
  }
  answer.plan.push_back("done");
  return answer;
}

}  // namespace saycan::planner
