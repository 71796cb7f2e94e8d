// One declaration per option: its name, the hint of its value and its help text, from which a
// command's parser accepts the option and its --help describes it, so that the two cannot
// drift apart. Options that several commands share are declared once, in groups beside the
// code that reads them (kWorldOptions in world_loading.hpp, the DDS options in
// domain_options.hpp, the planner's in planner_loading.hpp), and a command includes the groups.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

namespace saycan::cli {

struct Option {
  std::string name;   // "robot", given as --robot
  std::string value;  // what its value is ("FILE"); empty for a flag, which takes none
  std::string help;   // one paragraph, wrapped to the terminal's width under the first line
};

using Options = std::vector<Option>;

// A command's options: its own and the groups it includes, in the order given.
Options join(std::initializer_list<Options> groups);

// The lines of --help for `options`, one "  --name VALUE   help" each, their help texts
// starting in one column and wrapped within kHelpWidth.
inline constexpr std::size_t kHelpWidth = 100;
std::string options_help(const Options& options);

}  // namespace saycan::cli
