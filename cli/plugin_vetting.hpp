// Plugins are loaded first in a short-lived child process, `saycan plugin-check FILE`, so that
// a plugin whose loading crashes (a damaged library, a constructor that faults) or never ends
// is skipped with its reason, and the process that loads plugins for real (the service above
// all) stays up.
#pragma once

#include "cli/cli.hpp"
#include "skills/plugin_loader.hpp"

#include <chrono>

namespace saycan::cli {

// How long a check may take; a plugin's entry point registers skills and returns.
inline constexpr std::chrono::seconds kPluginCheckTimeout{30};

// Runs this executable's plugin-check on each plugin, with the command's --scene. Lets a
// plugin through when the check ran to its verdict, whatever that was (the real load refuses
// it again, with the same reason); skips it when the check crashed, timed out or ended
// without a verdict.
skills::PluginVetter child_process_vetter(const Args& args);

}  // namespace saycan::cli
