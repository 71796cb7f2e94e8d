// A second robot made from the shipped one: its URDF under another robot name, so that it
// loads and plans as the shipped robot does but is another robot by name and digest, the way
// a value function trained for one robot must not drive it.
#pragma once

#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace saycan::test {

// Writes NAME/NAME.urdf and NAME/NAME.json into `dir` and returns the profile, which names no
// SRDF and no affordance model.
inline std::filesystem::path write_other_robot(const TempDir& dir, const std::string& name = "other_robot") {
  const std::filesystem::path shipped = SAYCAN_MODELS_DIR "/robot";
  std::string urdf = file_text(shipped / "saycan_robot.urdf");
  const std::string tag = "<robot name=\"saycan_robot\"";
  urdf.replace(urdf.find(tag), tag.size(), "<robot name=\"" + name + "\"");
  dir.write(name + "/" + name + ".urdf", urdf);
  auto profile = nlohmann::json::parse(file_text(shipped / "saycan_robot.json"));
  profile.erase("srdf");
  profile.erase("affordance");
  profile["urdf"] = name + ".urdf";
  return dir.write(name + "/" + name + ".json", profile.dump(2));
}

}  // namespace saycan::test
