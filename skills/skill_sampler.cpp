#include "skills/skill_sampler.hpp"

#include <map>
#include <stdexcept>

namespace saycan::skills {

const Skill& sample_skill(const SkillRegistry& registry, const sim::SymbolicState& state, std::mt19937_64& rng,
                          double feasible_share, const std::function<bool(const Skill&)>& allowed) {
  std::map<std::string, std::vector<const Skill*>> feasible;
  std::vector<const Skill*> any;
  for (const auto& e : registry.entries()) {
    if (allowed && !allowed(*e.skill)) continue;
    any.push_back(e.skill.get());
    auto probe = state;
    if (e.skill->apply_ideal(probe)) feasible[e.skill->family()].push_back(e.skill.get());
  }
  if (any.empty()) throw std::invalid_argument("no skills to sample from");
  if (!feasible.empty() && std::uniform_real_distribution<double>(0, 1)(rng) < feasible_share) {
    auto family = feasible.begin();
    std::advance(family, static_cast<long>(std::uniform_int_distribution<std::size_t>(0, feasible.size() - 1)(rng)));
    return *family->second[std::uniform_int_distribution<std::size_t>(0, family->second.size() - 1)(rng)];
  }
  return *any[std::uniform_int_distribution<std::size_t>(0, any.size() - 1)(rng)];
}

}  // namespace saycan::skills
