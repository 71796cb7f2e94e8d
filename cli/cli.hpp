// The command line's small parts: options parsed strictly (an unknown option or a missing
// value is a usage error naming it), and the table of subcommands.
#pragma once

#include "cli/option.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace saycan::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // Only the `declared` options are accepted: a flag takes no value (--json), any other option
  // one (--seed 3 or --seed=3). Everything after "--", and every word that is not an option, is
  // positional. An option given twice means its last value, except to values(), which has
  // them all.
  Args(const std::vector<std::string>& words, const Options& declared);

  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  // Every value of an option that may be repeated (--min a=1 --min b=2), in their order.
  std::vector<std::string> values(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  long long integer_or(const std::string& name, long long fallback, long long min, long long max) const;
  double number_or(const std::string& name, double fallback, double min, double max) const;
  // The comma-separated items an option gives (--model a.gguf,b.gguf), in their order, empty
  // ones left out; none when it is absent. names() is the same as a set (--exclude lime,apple).
  std::vector<std::string> list(const std::string& name) const;
  std::set<std::string> names(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::set<std::string> flags_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

struct Command {
  std::string name;     // "motion-demo", or "bench motion" for a command with a subject
  std::string summary;  // one line for `saycan --help`
  std::string about;    // the usage lines and what the command does, for `saycan NAME --help`
  Options options;      // every option it accepts, described after `about`
  std::function<int(const Args& args)> run;

  // The whole text of `saycan NAME --help`.
  std::string help() const { return about + "\n" + options_help(options); }
};

// Every command, in the order `saycan --help` lists them.
std::vector<Command> command_table();

// Rows of a step's score table that the commands print unless --all asks for every one.
inline constexpr std::size_t kTableRows = 5;

inline const Option kQuietOption = {"quiet", "", "no progress on stderr"};

Command motion_demo_command();
Command bench_motion_command();
Command skills_command();
Command bench_skills_command();
Command bench_lm_command();
Command world_command();
Command collect_command();
Command train_affordance_command();
Command eval_affordance_command();
Command learn_skill_command();
Command serve_command();
Command send_command();
Command scores_command();
Command status_command();
Command cancel_command();
Command reload_command();
Command security_init_command();
Command security_add_command();
Command bench_service_command();
Command bench_soak_command();
Command bench_decision_command();
Command tokenize_command();
Command run_command();
Command eval_command();
Command eval_lm_command();
Command plugin_check_command();
Command dashboard_command();
Command robot_setup_command();

}  // namespace saycan::cli
