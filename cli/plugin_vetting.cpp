#include "cli/plugin_vetting.hpp"

#include "base/child_process.hpp"

#include <nlohmann/json.hpp>

#include <cstring>
#include <stdexcept>

namespace saycan::cli {

skills::PluginVetter child_process_vetter(const Args& args) {
  const auto scene = args.value("scene");
  return [scene](const std::filesystem::path& file) -> std::optional<std::string> {
    // This very executable, even when a rebuild has replaced its file since it started.
    std::vector<std::string> argv = {"/proc/self/exe", "plugin-check", file.string(), "--json"};
    if (scene) argv.insert(argv.end(), {"--scene", *scene});
    base::ProgramRun run;
    try {
      run = base::run_program_within(argv, kPluginCheckTimeout);
    } catch (const std::runtime_error& e) {
      return std::string("no check process could be run (") + e.what() + "); skipped";
    }
    const std::string check = " in a check process (saycan plugin-check " + file.string() + "); skipped";
    if (run.timed_out) return "loading it took more than " + std::to_string(kPluginCheckTimeout.count()) + " s" + check;
    if (run.signal != 0) {
      const char* name = sigabbrev_np(run.signal);
      return "loading it crashed with signal " + std::to_string(run.signal) +
             (name ? std::string(" (SIG") + name + ")" : "") + check;
    }
    // A verdict is one JSON object with "loads"; anything else means the plugin ended the
    // process itself (exit() in its entry point), which would end this one too.
    const auto verdict = nlohmann::json::parse(run.output, nullptr, false);
    if (!verdict.is_object() || !verdict.contains("loads") || !verdict["loads"].is_boolean()) {
      return "loading it ended the process with status " + std::to_string(run.exit_status) + " before a verdict" +
             check;
    }
    return std::nullopt;
  };
}

}  // namespace saycan::cli
