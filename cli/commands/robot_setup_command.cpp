// saycan robot-setup: a robot set up once, in the role of MoveIt's Setup Assistant: its
// self-collision matrix sampled and written, with its named poses, as an SRDF beside its
// profile, so that every later load reads it instead of sampling again.
#include "cli/cli.hpp"
#include "sim/binary_io.hpp"
#include "sim/error.hpp"
#include "sim/robot_srdf.hpp"
#include "sim/self_collision_sampling.hpp"
#include "sim/srdf.hpp"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <system_error>

namespace saycan::cli {
namespace {

namespace fs = std::filesystem;

// Where the SRDF goes: --output, else the file the profile names, else PROFILE's name with .srdf.
fs::path output_of(const Args& args, const fs::path& profile, const std::optional<sim::SrdfSetting>& setting) {
  if (const auto out = args.value("output")) return *out;
  if (setting) return setting->file;
  return fs::path(profile).replace_extension(".srdf");
}

// Refused before the sampling, which may take a while: a folder that is not there or cannot be
// written, and a file that robot-setup did not write (a MoveIt configuration's own SRDF, or a
// mistyped --output naming the URDF), unless --force.
void check_output(const fs::path& out, bool force) {
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("cannot write " + out.string() + ": no folder " + dir.string());
  if (::access(dir.c_str(), W_OK) != 0)
    throw std::runtime_error("cannot write " + out.string() + ": " + sim::errno_text(errno));
  if (force || !fs::exists(out, ec)) return;
  std::string why;
  try {
    if (!sim::Srdf::load(out).digest.empty()) return;
    why = "an SRDF that robot-setup did not write (it records no digest)";
  } catch (const sim::SimError&) {
    why = "not an SRDF";
  }
  throw std::runtime_error(out.string() + " is " + why + "; --force replaces it, --output FILE writes elsewhere");
}

int run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("expected one robot profile, PROFILE.json");
  const fs::path profile = args.positional()[0];
  const int samples =
      static_cast<int>(args.integer_or("samples", sim::kSelfCollisionSamples, 1, 100 * sim::kSelfCollisionSamples));
  const bool quiet = args.flag("quiet");
  std::optional<sim::SrdfSetting> setting;
  try {
    setting = sim::srdf_setting(profile);
  } catch (const sim::SimError& e) {
    throw sim::SimError("robot profile '" + profile.string() + "': " + e.what());
  }
  const fs::path out = output_of(args, profile, setting);
  check_output(out, args.flag("force"));

  const auto began = std::chrono::steady_clock::now();
  auto shown = began;
  const auto srdf = sim::set_up_robot_srdf(profile, samples, [&](int sampled) {
    // A few lines a second: a robot of primitives samples in a tenth of one.
    const auto now = std::chrono::steady_clock::now();
    if (quiet || (now - shown < std::chrono::milliseconds(250) && sampled < samples)) return;
    shown = now;
    std::cerr << "\r\033[Ksampling self-collisions: " << sampled << "/" << samples << " states" << std::flush;
  });
  if (!quiet) std::cerr << "\r\033[K";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  const std::string xml = srdf.to_xml();
  try {
    sim::write_file_atomically(out, {reinterpret_cast<const std::uint8_t*>(xml.data()), xml.size()});
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write " + out.string() + ": " + e.what());
  }

  std::map<std::string, int> reasons;
  for (const auto& d : srdf.disabled) ++reasons[d.reason];
  std::string counts;
  for (const auto& [reason, n] : reasons) counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + reason;
  std::cout << "wrote " << out.string() << ": " << srdf.disabled.size() << " pairs of links not checked ("
            << (counts.empty() ? "none" : counts) << "), " << srdf.states.size() << " poses, digest " << srdf.digest
            << "; sampled " << samples << " states in " << std::fixed << std::setprecision(1) << seconds << " s\n";
  std::error_code ec;
  if (!setting || !fs::equivalent(setting->file, out, ec)) {
    const fs::path named = fs::relative(out, profile.parent_path().empty() ? "." : profile.parent_path(), ec);
    std::cout << "the profile does not name it: add \"srdf\": \"" << (ec ? out : named).string() << "\" to "
              << profile.string() << " for its loads to read it\n";
  }
  return 0;
}

}  // namespace

Command robot_setup_command() {
  return {"robot-setup", "sample a robot's self-collision matrix once and write it as an SRDF beside its profile",
          "usage: saycan robot-setup PROFILE.json [--output FILE] [--samples N] [--force] [--quiet]\n"
          "\n"
          "Sets a robot up once, as MoveIt's Setup Assistant does: samples which pairs of its links are\n"
          "adjacent, always or never in contact, and writes them with the profile's named poses as an\n"
          "SRDF, by default the file the profile names in \"srdf\" (else PROFILE.srdf). Every later load\n"
          "reads the matrix from it instead of sampling again. The SRDF records a digest of the URDF and\n"
          "meshes it was sampled from; once either changes, loads refuse it until this command is run\n"
          "again (or the profile sets \"srdf_when_stale\": \"recompute\").\n",
          join({{
              {"output", "FILE", "write the SRDF here instead"},
              {"samples", "N",
               "sample N joint states (default " + std::to_string(sim::kSelfCollisionSamples) +
                   ", what a load without an SRDF samples)"},
              {"force", "", "replace a file that robot-setup did not write (a MoveIt configuration's SRDF)"},
              kQuietOption,
          }}),
          run};
}

}  // namespace saycan::cli
