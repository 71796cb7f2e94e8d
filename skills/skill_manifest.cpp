#include "skills/skill_manifest.hpp"

#include "skills/composite_skill.hpp"
#include "skills/json_lines.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

namespace saycan::skills {
namespace {

using json = nlohmann::json;
using pointer = json::json_pointer;

struct Declared {
  std::string text;
  std::vector<std::string> steps;
  pointer at;  // of the skill's object in the manifest
};

class ManifestReader {
 public:
  explicit ManifestReader(const std::filesystem::path& file) : file_(file.string()) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ManifestError(file_ + ": cannot be opened");
    std::ostringstream raw;
    raw << in.rdbuf();
    if (in.bad()) throw ManifestError(file_ + ": cannot be read");
    text_ = raw.str();
  }

  std::vector<Declared> read() {
    try {
      document_ = json::parse(text_);
    } catch (const json::parse_error& e) {
      // nlohmann's message carries "[json.exception...] parse error at line L, column C: "; the
      // line leads ours, and the column adds nothing a person fixing a manifest needs.
      std::string why = e.what();
      if (const auto column = why.find("column"); column != std::string::npos) {
        if (const auto colon = why.find(": ", column); colon != std::string::npos) why.erase(0, colon + 2);
      }
      fail_at(JsonLines::line_at(text_, e.byte == 0 ? 0 : e.byte - 1), "invalid JSON: " + why);
    } catch (const json::exception& e) {
      throw ManifestError(file_ + ": invalid JSON: " + e.what());
    }
    lines_.emplace(text_);

    const pointer root;
    if (!document_.is_object()) fail(root, "expected an object {\"skills\": [...]}");
    for (const auto& item : document_.items()) {
      if (item.key() != "skills") fail(root / item.key(), "unknown key '" + item.key() + "' (a manifest has only \"skills\")");
    }
    if (!document_.contains("skills")) fail(root, "missing \"skills\"");
    const pointer skills = root / "skills";
    if (!document_.at(skills).is_array()) fail(skills, "\"skills\" must be an array of {\"text\", \"steps\"}");

    std::vector<Declared> declared;
    for (std::size_t i = 0; i < document_.at(skills).size(); ++i) declared.push_back(skill(skills / i));
    return declared;
  }

  [[noreturn]] void fail(const pointer& where, const std::string& what) const { fail_at(lines_->line(where), what); }

 private:
  [[noreturn]] void fail_at(int line, const std::string& what) const {
    throw ManifestError(file_ + ":" + std::to_string(line) + ": " + what);
  }

  Declared skill(const pointer& at) const {
    const json& s = document_.at(at);
    const std::string name = "skills[" + at.back() + "]";
    if (!s.is_object()) fail(at, name + " must be an object {\"text\", \"steps\"}");
    for (const auto& item : s.items()) {
      const std::string& key = item.key();
      if (key != "text" && key != "steps") fail(at / key, name + ": unknown key '" + key + "' (known: text, steps)");
    }
    if (!s.contains("text")) fail(at, name + ": missing \"text\"");
    if (!s.contains("steps")) fail(at, name + ": missing \"steps\"");
    const json& text = s.at("text");
    if (!text.is_string() || text.get_ref<const std::string&>().empty()) fail(at / "text", name + ".text must be a non-empty string");
    Declared d{text.get<std::string>(), {}, at};
    const json& steps = s.at("steps");
    if (!steps.is_array() || steps.empty()) fail(at / "steps", name + ".steps must be a non-empty array of skill texts");
    for (std::size_t j = 0; j < steps.size(); ++j) {
      if (!steps[j].is_string()) fail(at / "steps" / j, name + ".steps[" + std::to_string(j) + "] must be a skill text");
      d.steps.push_back(steps[j].get<std::string>());
    }
    return d;
  }

  std::string file_;
  std::string text_;
  json document_;
  std::optional<JsonLines> lines_;
};

std::string in_quotes(const std::string& text) { return "\"" + text + "\""; }

}  // namespace

std::size_t load_manifest(const std::filesystem::path& file, SkillRegistry& registry) {
  ManifestReader reader(file);
  const std::vector<Declared> declared = reader.read();

  std::map<std::string, std::size_t> local;  // text -> index in `declared`
  for (std::size_t i = 0; i < declared.size(); ++i) {
    const Declared& d = declared[i];
    if (const auto* e = registry.entry(d.text)) {
      reader.fail(d.at / "text", "skill " + in_quotes(d.text) + " is already registered (" + e->origin + ")");
    }
    if (const auto [it, fresh] = local.emplace(d.text, i); !fresh) {
      reader.fail(d.at / "text", "skill " + in_quotes(d.text) + " is declared twice (first as skills[" + std::to_string(it->second) + "])");
    }
  }
  for (const Declared& d : declared) {
    for (std::size_t j = 0; j < d.steps.size(); ++j) {
      if (!local.count(d.steps[j]) && registry.find(d.steps[j]) == nullptr) {
        reader.fail(d.at / "steps" / j, "unknown skill '" + d.steps[j] + "' in " + in_quotes(d.text));
      }
    }
  }

  // Depth first through the manifest's own skills (registered ones cannot lead back into it):
  // a skill met again while still on the path closes a cycle.
  enum class Mark { unseen, on_path, done };
  std::vector<Mark> marks(declared.size(), Mark::unseen);
  std::vector<std::shared_ptr<const Skill>> built(declared.size());
  std::vector<std::string> path;
  std::function<void(std::size_t)> build = [&](std::size_t i) {
    const Declared& d = declared[i];
    marks[i] = Mark::on_path;
    path.push_back(d.text);
    std::vector<std::shared_ptr<const Skill>> steps;
    for (std::size_t j = 0; j < d.steps.size(); ++j) {
      const auto it = local.find(d.steps[j]);
      if (it == local.end()) {
        steps.push_back(registry.entry(d.steps[j])->skill);
        continue;
      }
      const std::size_t k = it->second;
      if (marks[k] == Mark::on_path) {
        std::string through;
        for (auto p = std::find(path.begin(), path.end(), d.steps[j]) + 1; p != path.end(); ++p) {
          through += (through.empty() ? "" : " -> ") + in_quotes(*p);
        }
        reader.fail(d.at / "steps" / j, "skill " + in_quotes(d.steps[j]) + " refers to itself" + (through.empty() ? "" : " through " + through));
      }
      if (marks[k] == Mark::unseen) build(k);
      steps.push_back(built[k]);
    }
    built[i] = std::make_shared<CompositeSkill>(d.text, std::move(steps));
    marks[i] = Mark::done;
    path.pop_back();
  };
  for (std::size_t i = 0; i < declared.size(); ++i) {
    if (marks[i] == Mark::unseen) build(i);
  }
  for (auto& skill : built) registry.add(std::move(skill), file.string());
  return built.size();
}

}  // namespace saycan::skills
