// --min KEY=VALUE: floors under a benchmark command's figures, so that a script or CI fails
// when one drops instead of reading a table. KEY names a number of the command's --json output,
// the members of nested objects joined by dots (families.drawer.plan_success).
#pragma once

#include "cli/cli.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace saycan::cli {

inline constexpr const char* kMinOption = "min";

// The --min option of a command, its help with `example` a key of that command's figures.
Option min_option(std::string_view example);

class FigureFloors {
 public:
  // Every --min of `args`; a usage error for one that is not KEY=NUMBER, before any figure is
  // measured.
  explicit FigureFloors(const Args& args);

  // Once the figures are printed: a usage error for a KEY that names none of them (listing
  // those there are), else a failure naming each figure below its floor, its value and the floor.
  void check(const nlohmann::json& figures) const;

 private:
  struct Floor {
    std::string key;
    double min = 0.0;
  };
  std::vector<Floor> floors_;
};

}  // namespace saycan::cli
