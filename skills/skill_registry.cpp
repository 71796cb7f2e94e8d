#include "skills/skill_registry.hpp"

#include <stdexcept>

namespace saycan::skills {

void SkillRegistry::add(std::shared_ptr<const Skill> skill, std::string origin) {
  if (!skill || skill->text().empty()) throw std::invalid_argument("a skill needs a non-empty text");
  if (const Entry* e = entry(skill->text())) {
    throw std::invalid_argument("the skill '" + skill->text() + "' is already registered (" + e->origin + ")");
  }
  index_.emplace(skill->text(), entries_.size());
  entries_.push_back({std::move(skill), std::move(origin)});
}

const SkillRegistry::Entry* SkillRegistry::entry(std::string_view text) const {
  const auto it = index_.find(text);
  return it == index_.end() ? nullptr : &entries_[it->second];
}

std::vector<std::string> SkillRegistry::texts() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.skill->text());
  return out;
}

const Skill* SkillRegistry::find(std::string_view text) const {
  const Entry* e = entry(text);
  return e != nullptr ? e->skill.get() : nullptr;
}

const Skill& SkillRegistry::at(std::string_view text) const {
  const Skill* s = find(text);
  if (s == nullptr) throw std::out_of_range("unknown skill '" + std::string(text) + "'");
  return *s;
}

}  // namespace saycan::skills
