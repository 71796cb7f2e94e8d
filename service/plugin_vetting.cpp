#include "service/plugin_vetting.hpp"

#include "bench/subprocess.hpp"

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>

namespace saycan::cli {

skills::PluginVetter child_process_vetter(const Args& args) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const auto scene = args.value("scene");
  return [self, scene](const std::filesystem::path& file) -> std::optional<std::string> {
    std::vector<std::string> argv = {self, "plugin-check", file.string(), "--json"};
    if (scene) argv.insert(argv.end(), {"--scene", *scene});
    const bench::ProgramRun run = bench::run_program_within(argv, kPluginCheckTimeout);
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
