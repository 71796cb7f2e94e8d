// saycan: one binary, one subcommand per job. Every command answers --help, exits 0 on
// success, 2 on a usage error and 1 on any other failure, with a one-line reason on stderr.
#include "cli/cli.hpp"

#include <exception>
#include <iostream>

namespace {

void print_overview(const std::vector<saycan::cli::Command>& table) {
  std::cout << "usage: saycan COMMAND [OPTIONS]\n\n"
               "A SayCan-style task planner for a simulated mobile manipulator.\n\ncommands:\n";
  for (const auto& c : table) {
    std::cout << "  " << c.name << std::string(c.name.size() < 18 ? 18 - c.name.size() : 1, ' ') << c.summary << "\n";
  }
  std::cout << "\nRun 'saycan COMMAND --help' for a command's options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  const auto table = saycan::cli::command_table();
  if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    print_overview(table);
    return words.empty() ? 2 : 0;
  }
  // A command is named by one word, or by two ("bench motion").
  const saycan::cli::Command* chosen = nullptr;
  std::size_t used = 0;
  for (const auto& c : table) {
    const bool two = words.size() >= 2 && c.name == words[0] + " " + words[1];
    if (two || c.name == words[0]) {
      chosen = &c;
      used = two ? 2 : 1;
      break;
    }
  }
  if (chosen == nullptr) {
    std::string near;
    for (const auto& c : table) {
      if (c.name.rfind(words[0] + " ", 0) == 0) near += (near.empty() ? "" : ", ") + c.name;
    }
    std::cerr << "saycan: unknown command '" << words[0] << "'" << (near.empty() ? "" : " (did you mean " + near + "?)")
              << "; see 'saycan --help'\n";
    return 2;
  }
  const std::vector<std::string> rest(words.begin() + static_cast<long>(used), words.end());
  for (const auto& w : rest) {
    if (w == "--") break;
    if (w == "--help" || w == "-h") {
      std::cout << chosen->help();
      return 0;
    }
  }
  try {
    return chosen->run(saycan::cli::Args(rest, chosen->options));
  } catch (const saycan::cli::UsageError& e) {
    std::cerr << "saycan " << chosen->name << ": " << e.what() << "; see 'saycan " << chosen->name << " --help'\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "saycan " << chosen->name << ": " << e.what() << "\n";
    return 1;
  }
}
