// Phrasings of skills: requests, in people's words, for which a skill is what the robot should
// do. A skill's author gives them beside a plugin or manifest, in DIR/NAME.phrasings,
//
//   {"phrasings": {"wave to the user": ["wave at me", "say hello with your arm"],
//                  "sweep the floor":  ["the floor is dusty, clean it"]}}
//
// and `saycan learn-skill` teaches the language model to say the skill after them
// (planner/phrasing_adaptation.hpp). Each key must name a registered skill. Limits, each named
// in its error: the file 1 MiB, 1,000 skills, 500 requests a skill, 500 bytes a request;
// arrays and objects nested at most 64 deep (sim/json_reader.hpp).
#pragma once

#include "skills/skill_registry.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace saycan::skills {

// "FILE:LINE: what", e.g. `household.phrasings:3: unknown skill 'wave to teh user'`.
class PhrasingsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SkillPhrasings {
  std::string skill;
  std::vector<std::string> requests;
};

inline constexpr std::size_t kPhrasingsFileBytes = 1 << 20;
inline constexpr std::size_t kPhrasedSkills = 1000;
inline constexpr std::size_t kPhrasingsPerSkill = 500;
inline constexpr std::size_t kPhrasingBytes = 500;

// The phrasings of one file, in its order; throws PhrasingsError when it is not a regular file
// within the size limit, or when parse_phrasings refuses its text.
std::vector<SkillPhrasings> load_phrasings(const std::filesystem::path& file, const SkillRegistry& registry);

// The phrasings of `text`, the content of `file` (which only names it in errors); throws
// PhrasingsError when it is not JSON, nests deeper than the JSON limit, is not of the form
// above, breaks a limit or names a skill `registry` lacks.
std::vector<SkillPhrasings> parse_phrasings(const std::string& text, const std::string& file,
                                            const SkillRegistry& registry);

}  // namespace saycan::skills
