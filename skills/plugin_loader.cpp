#include "skills/plugin_loader.hpp"

#include "skills/elf_check.hpp"
#include "skills/shared_library.hpp"
#include "skills/skill_manifest.hpp"
#include "skills/skill_plugin.h"

#include <algorithm>
#include <optional>

namespace saycan::skills {
namespace {

using RegisterSkills = int (*)(PluginContext*);

// A plugin's skill together with its library. Members are destroyed in reverse order, so the
// skill (whose vtable and destructor are the library's code) goes before the library closes.
struct PinnedSkill {
  std::shared_ptr<const SharedLibrary> library;
  std::shared_ptr<const Skill> skill;
};

// Holds what the plugin adds until its entry point has returned successfully, so that a
// plugin that fails halfway leaves nothing in the registry.
class StagingContext final : public PluginContext {
 public:
  StagingContext(const SkillRegistry& registry, const sim::Scene& scene, std::shared_ptr<const SharedLibrary> library)
      : registry_(registry), scene_(scene), library_(std::move(library)) {}

  const sim::Scene& scene() const override { return scene_; }
  const SkillRegistry& registry() const override { return registry_; }

  void add(std::shared_ptr<const Skill> skill) override {
    std::string problem;
    if (!skill || skill->text().empty()) {
      problem = "registers a skill without a text";
    } else if (const auto* e = registry_.entry(skill->text())) {
      problem = "registers '" + skill->text() + "', which is already registered (" + e->origin + ")";
    } else if (std::any_of(staged_.begin(), staged_.end(), [&](const auto& s) { return s->text() == skill->text(); })) {
      problem = "registers '" + skill->text() + "' twice";
    }
    if (!problem.empty()) {
      if (!rejection_) rejection_ = problem;
      throw std::invalid_argument(problem);
    }
    const Skill* raw = skill.get();
    auto pinned = std::make_shared<const PinnedSkill>(PinnedSkill{library_, std::move(skill)});
    staged_.emplace_back(std::move(pinned), raw);
  }

  const std::optional<std::string>& rejection() const { return rejection_; }
  std::vector<std::shared_ptr<const Skill>>& staged() { return staged_; }

 private:
  const SkillRegistry& registry_;
  const sim::Scene& scene_;
  std::shared_ptr<const SharedLibrary> library_;
  std::vector<std::shared_ptr<const Skill>> staged_;
  std::optional<std::string> rejection_;  // the first add() refused, even if the plugin caught it
};

}  // namespace

std::vector<std::filesystem::path> plugin_files(const std::filesystem::path& directory, const std::string& extension) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::size_t load_plugin(const std::filesystem::path& file, SkillRegistry& registry, const sim::Scene& scene) {
  const auto error = [&](const std::string& what) { return PluginError(file.string() + ": " + what); };
  if (const auto problem = elf_problem(file)) throw error("cannot be loaded: " + *problem);
  std::shared_ptr<const SharedLibrary> library;
  try {
    library = std::make_shared<const SharedLibrary>(file);
  } catch (const SharedLibraryError& e) {
    throw error(std::string("cannot be loaded: ") + e.what());
  }
  const auto* abi = static_cast<const int*>(library->symbol("saycan_skill_plugin_abi"));
  if (abi == nullptr) throw error("does not export saycan_skill_plugin_abi (not a saycan skill plugin?)");
  if (*abi != SAYCAN_SKILL_PLUGIN_ABI) {
    throw error("was built for skill plugin ABI " + std::to_string(*abi) + ", this saycan has ABI " +
                std::to_string(SAYCAN_SKILL_PLUGIN_ABI));
  }
  const auto entry = reinterpret_cast<RegisterSkills>(library->symbol("saycan_register_skills"));
  if (entry == nullptr) throw error("does not export saycan_register_skills");

  StagingContext context(registry, scene, library);
  int status = 0;
  try {
    status = entry(&context);
  } catch (const std::exception& e) {
    if (!context.rejection()) throw error(std::string("saycan_register_skills threw: ") + e.what());
  } catch (...) {
    if (!context.rejection()) throw error("saycan_register_skills threw something that is not a std::exception");
  }
  if (context.rejection()) throw error(*context.rejection());
  if (status != 0) throw error("saycan_register_skills returned " + std::to_string(status));
  auto& staged = context.staged();
  const std::size_t count = staged.size();
  for (auto& skill : staged) registry.add(std::move(skill), file.string());
  return count;
}

PluginLoadReport load_plugin_directory(const std::filesystem::path& directory, SkillRegistry& registry,
                                       const sim::Scene& scene, const PluginVetter& vet) {
  if (!std::filesystem::is_directory(directory))
    throw std::runtime_error("the plugin directory '" + directory.string() + "' is not a directory");
  PluginLoadReport report;
  for (const auto& file : plugin_files(directory, ".so")) {
    if (vet) {
      if (auto why = vet(file)) {
        report.skipped.push_back({file, file.string() + ": " + *why});
        continue;
      }
    }
    try {
      report.loaded.push_back({file, load_plugin(file, registry, scene)});
    } catch (const PluginError& e) {
      report.skipped.push_back({file, e.what()});
    }
  }
  for (const auto& file : plugin_files(directory, ".json")) {
    try {
      report.loaded.push_back({file, load_manifest(file, registry)});
    } catch (const ManifestError& e) {
      report.skipped.push_back({file, e.what()});
    }
  }
  return report;
}

}  // namespace saycan::skills
