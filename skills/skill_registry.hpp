// Every skill the robot has, by its text: the built-in families, skills that plugins
// registered, and skills composed in manifests. Nothing else in the core knows them by name.
#pragma once

#include "skills/skill.hpp"

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace saycan::skills {

class SkillRegistry {
 public:
  struct Entry {
    std::shared_ptr<const Skill> skill;
    std::string origin;  // "built-in", a plugin's file, a manifest's file
  };

  // Throws std::invalid_argument when the text is empty or already registered.
  void add(std::shared_ptr<const Skill> skill, std::string origin);
  const Skill* find(std::string_view text) const;
  // The whole entry, for a caller that must share the skill or name where it came from.
  const Entry* entry(std::string_view text) const;
  // Throws std::out_of_range naming the text when there is no such skill.
  const Skill& at(std::string_view text) const;
  const std::vector<Entry>& entries() const { return entries_; }
  std::size_t size() const { return entries_.size(); }
  // The skills' texts, in the registry's order: the candidates the language model scores.
  std::vector<std::string> texts() const;

 private:
  std::vector<Entry> entries_;
  // text -> index in entries_: a manifest of many skills looks each of them up.
  std::map<std::string, std::size_t, std::less<>> index_;
};

}  // namespace saycan::skills
