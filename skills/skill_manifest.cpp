#include "skills/skill_manifest.hpp"

#include "sim/json_reader.hpp"
#include "sim/regular_file.hpp"
#include "skills/composite_skill.hpp"
#include "skills/json_lines.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <optional>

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
    try {
      text_ = sim::read_regular_file(file, kMaxManifestBytes, "a skill manifest");
    } catch (const sim::FileReadError& e) {
      throw ManifestError(e.what());
    }
  }

  std::vector<Declared> read() {
    try {
      document_ = sim::parse_json(text_);
    } catch (const sim::NotJsonError& e) {
      // The line leads ours, and the column adds nothing a person fixing a manifest needs.
      if (e.byte) fail_at(JsonLines::line_at(text_, *e.byte - 1), std::string("invalid JSON: ") + e.what());
      throw ManifestError(file_ + ": invalid JSON: " + e.what());
    }
    lines_.emplace(text_);

    const pointer root;
    if (!document_.is_object()) fail(root, "expected an object {\"skills\": [...]}");
    for (const auto& item : document_.items()) {
      if (item.key() != "skills")
        fail(root / item.key(), "unknown key '" + item.key() + "' (a manifest has only \"skills\")");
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
    if (!text.is_string() || text.get_ref<const std::string&>().empty())
      fail(at / "text", name + ".text must be a non-empty string");
    Declared d{text.get<std::string>(), {}, at};
    const json& steps = s.at("steps");
    if (!steps.is_array() || steps.empty())
      fail(at / "steps", name + ".steps must be a non-empty array of skill texts");
    for (std::size_t j = 0; j < steps.size(); ++j) {
      if (!steps[j].is_string())
        fail(at / "steps" / j, name + ".steps[" + std::to_string(j) + "] must be a skill text");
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
      reader.fail(d.at / "text", "skill " + in_quotes(d.text) + " is declared twice (first as skills[" +
                                     std::to_string(it->second) + "])");
    }
  }
  for (const Declared& d : declared) {
    for (std::size_t j = 0; j < d.steps.size(); ++j) {
      if (!local.count(d.steps[j]) && registry.find(d.steps[j]) == nullptr) {
        reader.fail(d.at / "steps" / j, "unknown skill '" + d.steps[j] + "' in " + in_quotes(d.text));
      }
    }
  }

  // Depth first through the manifest's own skills (registered ones cannot lead back into it),
  // with a stack of its own: a chain of 30,000 composites must not overflow the thread's. A
  // skill met again while still on the path closes a cycle.
  enum class Mark { unseen, on_path, done };
  std::vector<Mark> marks(declared.size(), Mark::unseen);
  std::vector<std::shared_ptr<const Skill>> built(declared.size());
  struct Visit {
    std::size_t skill;
    std::size_t next_step = 0;
  };
  std::vector<Visit> path;
  const auto finish = [&](std::size_t i) {
    const Declared& d = declared[i];
    std::vector<std::shared_ptr<const Skill>> steps;
    for (const auto& step : d.steps) {
      const auto it = local.find(step);
      steps.push_back(it == local.end() ? registry.entry(step)->skill : built[it->second]);
    }
    auto skill = std::make_shared<const CompositeSkill>(d.text, std::move(steps));
    if (skill->depth() > kMaxCompositeDepth) {
      reader.fail(d.at / "steps", "skill " + in_quotes(d.text) + " nests composite skills more than " +
                                      std::to_string(kMaxCompositeDepth) + " deep (the limit for a manifest)");
    }
    if (skill->expanded_steps() > kMaxCompositeSteps) {
      reader.fail(d.at / "steps",
                  "skill " + in_quotes(d.text) + " expands to more than " + std::to_string(kMaxCompositeSteps) +
                      " steps, counting each shared step every time it runs (the limit for a manifest)");
    }
    built[i] = std::move(skill);
    marks[i] = Mark::done;
  };
  for (std::size_t root = 0; root < declared.size(); ++root) {
    if (marks[root] != Mark::unseen) continue;
    marks[root] = Mark::on_path;
    path.push_back({root});
    while (!path.empty()) {
      Visit& visit = path.back();
      const Declared& d = declared[visit.skill];
      if (visit.next_step == d.steps.size()) {
        finish(visit.skill);
        path.pop_back();
        continue;
      }
      const std::size_t j = visit.next_step++;
      const auto it = local.find(d.steps[j]);
      if (it == local.end()) continue;
      const std::size_t k = it->second;
      if (marks[k] == Mark::on_path) {
        std::string through;
        auto on = std::find_if(path.begin(), path.end(), [&](const Visit& v) { return v.skill == k; });
        for (++on; on != path.end(); ++on)
          through += (through.empty() ? "" : " -> ") + in_quotes(declared[on->skill].text);
        reader.fail(d.at / "steps" / j, "skill " + in_quotes(d.steps[j]) + " refers to itself" +
                                            (through.empty() ? "" : " through " + through));
      }
      if (marks[k] == Mark::unseen) {
        marks[k] = Mark::on_path;
        path.push_back({k});
      }
    }
  }
  for (auto& skill : built) registry.add(std::move(skill), file.string());
  return built.size();
}

}  // namespace saycan::skills
