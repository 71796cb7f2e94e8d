// Skill manifests: new skills declared in JSON as sequences of skills that already exist,
//
//   {"skills": [{"text": "throw away the coke can",
//                "steps": ["find a coke can", "pick up the coke can", "go to the trash can", "put down the coke
//                can"]}]}
//
// A step names a registered skill (built-in, from a plugin, from an earlier manifest) or a
// skill of the same manifest, before or after it. A manifest loads whole or not at all.
#pragma once

#include "skills/skill_registry.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>

namespace saycan::skills {

// A manifest holds at most this; how deep and how far its skills expand is limited in
// composite_skill.hpp, and its JSON's nesting in sim/json_reader.hpp.
inline constexpr std::uint64_t kMaxManifestBytes = std::uint64_t{16} << 20;

// "FILE:LINE: what", e.g. `manifest.json:4: unknown skill 'fnid a coke can' in "throw away the coke can"`.
class ManifestError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Adds every skill of the manifest to `registry` with the file as its origin, and returns how
// many; throws ManifestError, having added none, when the file cannot be read, is not JSON, is
// not a manifest, or a skill repeats a text, names an unknown step or refers to itself.
std::size_t load_manifest(const std::filesystem::path& file, SkillRegistry& registry);

}  // namespace saycan::skills
