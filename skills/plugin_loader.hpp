// Loads a plugin directory: every `*.so` in it as a skill plugin (see skill_plugin.h), then
// every `*.json` as a skill manifest (see skill_manifest.hpp), each in the order of their
// names, so that a manifest may compose the plugins' skills. A file that fails is skipped with
// its reason and leaves none of its skills behind; the others load as if it were not there.
// The directory may also hold the phrasings of its skills (`*.phrasings`,
// skills/skill_phrasings.hpp) and the words a model learned from them (`*.words`,
// planner/learned_words.hpp), which `saycan learn-skill` and the planning commands read.
#pragma once

#include "skills/skill_registry.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace saycan::skills {

// "FILE: what", e.g. "plugins/wipe.so: was built for skill plugin ABI 3, this saycan has ABI 2".
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PluginLoadReport {
  struct Loaded {
    std::filesystem::path file;
    std::size_t skills = 0;
  };
  struct Skipped {
    std::filesystem::path file;
    std::string error;  // names the file itself, and for a manifest its line
  };
  std::vector<Loaded> loaded;
  std::vector<Skipped> skipped;
};

// Adds the plugin's skills to `registry` with the file as their origin and returns how many;
// throws PluginError, having added none, when it cannot be loaded (elf_check.hpp is asked
// first), lacks an entry point, was
// built for another ABI, or its entry point fails, throws or registers a text twice. Each skill
// keeps the library loaded for as long as the skill itself exists.
std::size_t load_plugin(const std::filesystem::path& file, SkillRegistry& registry, const sim::Scene& scene);

// The regular files of `directory` whose names end in `extension` (".so"), in name order.
std::vector<std::filesystem::path> plugin_files(const std::filesystem::path& directory, const std::string& extension);

// Decides whether a plugin may enter this process at all, before it is opened: the reason to
// skip it, or none. A command vets each plugin by loading it first in a child process
// (`saycan plugin-check`), so that one whose loading crashes is skipped, not fatal.
using PluginVetter = std::function<std::optional<std::string>(const std::filesystem::path& file)>;

// Throws std::runtime_error when `directory` is not a directory. Each `*.so` goes through
// `vet` first, when there is one.
PluginLoadReport load_plugin_directory(const std::filesystem::path& directory, SkillRegistry& registry,
                                       const sim::Scene& scene, const PluginVetter& vet = {});

}  // namespace saycan::skills
