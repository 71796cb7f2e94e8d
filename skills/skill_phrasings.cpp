#include "skills/skill_phrasings.hpp"

#include "skills/json_lines.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace saycan::skills {
namespace {

using json = nlohmann::json;

std::string read_bounded(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw PhrasingsError(file.string() + ": not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw PhrasingsError(file.string() + ": cannot be read: " + ec.message());
  if (size > kPhrasingsFileBytes) {
    throw PhrasingsError(file.string() + ": " + std::to_string(size) + " bytes, more than the limit of " +
                         std::to_string(kPhrasingsFileBytes) + " for a phrasings file");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream raw;
  raw << in.rdbuf();
  if (!in) throw PhrasingsError(file.string() + ": cannot be read");
  std::string text = raw.str();
  if (text.size() > kPhrasingsFileBytes) throw PhrasingsError(file.string() + ": grew past the limit while being read");
  return text;
}

}  // namespace

std::vector<SkillPhrasings> load_phrasings(const std::filesystem::path& file, const SkillRegistry& registry) {
  const std::string text = read_bounded(file);
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    throw PhrasingsError(file.string() + ":" + std::to_string(JsonLines::line_at(text, e.byte == 0 ? 0 : e.byte - 1)) +
                         ": invalid JSON");
  }
  const JsonLines lines(text);
  const auto fail = [&](const json::json_pointer& at, const std::string& what) {
    throw PhrasingsError(file.string() + ":" + std::to_string(lines.line(at)) + ": " + what);
  };
  const json::json_pointer root;
  if (!document.is_object() || document.size() != 1 || !document.contains("phrasings") || !document["phrasings"].is_object()) {
    fail(root, "expected {\"phrasings\": {\"SKILL\": [\"REQUEST\", ...], ...}}");
  }
  const json& skills = document["phrasings"];
  if (skills.size() > kPhrasedSkills) fail(root / "phrasings", "phrasings of " + std::to_string(skills.size()) + " skills, more than the limit of " + std::to_string(kPhrasedSkills));
  std::vector<SkillPhrasings> out;
  for (const auto& [skill, requests] : skills.items()) {
    const auto at = root / "phrasings" / skill;
    if (registry.find(skill) == nullptr) fail(at, "unknown skill '" + skill + "'");
    if (!requests.is_array() || requests.empty()) fail(at, "the phrasings of '" + skill + "' must be a non-empty array of requests");
    if (requests.size() > kPhrasingsPerSkill) {
      fail(at, std::to_string(requests.size()) + " phrasings of '" + skill + "', more than the limit of " + std::to_string(kPhrasingsPerSkill));
    }
    SkillPhrasings p{skill, {}};
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const json& r = requests[i];
      if (!r.is_string() || r.get_ref<const std::string&>().empty()) fail(at / i, "a phrasing of '" + skill + "' must be a non-empty string");
      if (r.get_ref<const std::string&>().size() > kPhrasingBytes) {
        fail(at / i, "a phrasing of '" + skill + "' longer than the limit of " + std::to_string(kPhrasingBytes) + " bytes");
      }
      p.requests.push_back(r.get<std::string>());
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace saycan::skills
