#include "skills/skill_phrasings.hpp"

#include "sim/json_reader.hpp"
#include "sim/regular_file.hpp"
#include "skills/json_lines.hpp"

#include <nlohmann/json.hpp>

namespace saycan::skills {
namespace {

using json = nlohmann::json;

}  // namespace

std::vector<SkillPhrasings> load_phrasings(const std::filesystem::path& file, const SkillRegistry& registry) {
  std::string text;
  try {
    text = sim::read_regular_file(file, kPhrasingsFileBytes, "a phrasings file");
  } catch (const sim::FileReadError& e) {
    throw PhrasingsError(e.what());
  }
  return parse_phrasings(text, file.string(), registry);
}

std::vector<SkillPhrasings> parse_phrasings(const std::string& text, const std::string& file,
                                            const SkillRegistry& registry) {
  json document;
  try {
    document = sim::parse_json(text);
  } catch (const sim::NotJsonError& e) {
    const std::string line = e.byte ? ":" + std::to_string(JsonLines::line_at(text, *e.byte - 1)) : "";
    throw PhrasingsError(file + line + ": invalid JSON: " + e.what());
  }
  const JsonLines lines(text);
  const auto fail = [&](const json::json_pointer& at, const std::string& what) {
    throw PhrasingsError(file + ":" + std::to_string(lines.line(at)) + ": " + what);
  };
  const json::json_pointer root;
  if (!document.is_object() || document.size() != 1 || !document.contains("phrasings") ||
      !document["phrasings"].is_object()) {
    fail(root, "expected {\"phrasings\": {\"SKILL\": [\"REQUEST\", ...], ...}}");
  }
  const json& skills = document["phrasings"];
  if (skills.size() > kPhrasedSkills)
    fail(root / "phrasings", "phrasings of " + std::to_string(skills.size()) + " skills, more than the limit of " +
                                 std::to_string(kPhrasedSkills));
  std::vector<SkillPhrasings> out;
  for (const auto& [skill, requests] : skills.items()) {
    const auto at = root / "phrasings" / skill;
    if (registry.find(skill) == nullptr) fail(at, "unknown skill '" + skill + "'");
    if (!requests.is_array() || requests.empty())
      fail(at, "the phrasings of '" + skill + "' must be a non-empty array of requests");
    if (requests.size() > kPhrasingsPerSkill) {
      fail(at, std::to_string(requests.size()) + " phrasings of '" + skill + "', more than the limit of " +
                   std::to_string(kPhrasingsPerSkill));
    }
    SkillPhrasings p{skill, {}};
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const json& r = requests[i];
      if (!r.is_string() || r.get_ref<const std::string&>().empty())
        fail(at / i, "a phrasing of '" + skill + "' must be a non-empty string");
      if (r.get_ref<const std::string&>().size() > kPhrasingBytes) {
        fail(at / i,
             "a phrasing of '" + skill + "' longer than the limit of " + std::to_string(kPhrasingBytes) + " bytes");
      }
      p.requests.push_back(r.get<std::string>());
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace saycan::skills
