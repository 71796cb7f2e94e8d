#include "skills/skill_sampler.hpp"

#include <map>
#include <stdexcept>

namespace saycan::skills {

const Skill& sample_skill(const SkillRegistry& registry, const sim::SymbolicState& state, std::mt19937_64& rng,
                          double feasible_share) {
  if (registry.size() == 0) throw std::invalid_argument("no skills to sample from");
  std::map<std::string, std::vector<const Skill*>> feasible;
  for (const auto& e : registry.entries()) {
    auto probe = state;
    if (e.skill->apply_ideal(probe)) feasible[e.skill->family()].push_back(e.skill.get());
  }
  if (!feasible.empty() && std::uniform_real_distribution<double>(0, 1)(rng) < feasible_share) {
    auto family = feasible.begin();
    std::advance(family, static_cast<long>(std::uniform_int_distribution<std::size_t>(0, feasible.size() - 1)(rng)));
    return *family->second[std::uniform_int_distribution<std::size_t>(0, family->second.size() - 1)(rng)];
  }
  return *registry.entries()[std::uniform_int_distribution<std::size_t>(0, registry.size() - 1)(rng)].skill;
}

}  // namespace saycan::skills
