// Every command's --help against the options it accepts: each accepted option is described,
// every option the text mentions is accepted, and the descriptions line up.
#include "cli/cli.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace saycan::cli {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string head_of(const Option& o) { return "  --" + o.name + (o.value.empty() ? "" : " " + o.value); }

TEST(CommandHelp, DescribesEveryAcceptedOptionOnce) {
  for (const auto& command : command_table()) {
    SCOPED_TRACE(command.name);
    std::set<std::string> declared;
    for (const auto& o : command.options)
      EXPECT_TRUE(declared.insert(o.name).second) << "--" << o.name << " declared twice";
    const auto lines = lines_of(command.help());
    for (const auto& o : command.options) {
      const auto head = head_of(o);
      int found = 0;
      for (const auto& line : lines) found += line.rfind(head + " ", 0) == 0 ? 1 : 0;
      EXPECT_EQ(found, 1) << head;
    }
  }
}

TEST(CommandHelp, MentionsOnlyAcceptedOptions) {
  const std::regex option("(^|[^-\\w])--([a-z][a-z0-9-]*)");
  for (const auto& command : command_table()) {
    SCOPED_TRACE(command.name);
    std::set<std::string> declared;
    for (const auto& o : command.options) declared.insert(o.name);
    // What the help says of another command, `saycan world --seed S`, is that command's.
    const std::string text = std::regex_replace(command.help(), std::regex("`saycan [^`]*`"), "");
    for (std::sregex_iterator it(text.begin(), text.end(), option), end; it != end; ++it) {
      const std::string name = (*it)[2];
      EXPECT_TRUE(declared.count(name) || name == "help")
          << "the help mentions --" << name << ", which the command does not accept";
    }
  }
}

TEST(CommandHelp, AcceptsExactlyTheDeclaredOptions) {
  for (const auto& command : command_table()) {
    SCOPED_TRACE(command.name);
    for (const auto& o : command.options) {
      std::vector<std::string> words = {"--" + o.name};
      if (!o.value.empty()) words.push_back("x");
      EXPECT_NO_THROW(Args(words, command.options)) << "--" << o.name;
    }
    try {
      Args({"--no-such-option"}, command.options);
      ADD_FAILURE() << "--no-such-option accepted";
    } catch (const UsageError& e) {
      EXPECT_STREQ(e.what(), "unknown option --no-such-option");
    }
  }
}

TEST(CommandHelp, AlignsTheOptionsInOneColumn) {
  for (const auto& command : command_table()) {
    SCOPED_TRACE(command.name);
    std::size_t column = 0;
    std::set<std::string> heads;
    for (const auto& o : command.options) {
      column = std::max(column, head_of(o).size() + 2);
      heads.insert(head_of(o));
    }
    const auto lines = lines_of(options_help(command.options));
    ASSERT_EQ(lines.front().rfind("  --", 0), 0U);
    for (const auto& line : lines) {
      ASSERT_GT(line.size(), column) << line;
      // An option's line, its head padded to the column, or a line of its help continued there.
      const auto lead = line.substr(0, column);
      const auto head = lead.substr(0, lead.find_last_not_of(' ') + 1);
      EXPECT_TRUE(head.empty() || heads.count(head)) << line;
      EXPECT_NE(line[column], ' ') << line;
      EXPECT_LE(line.size(), std::max(kHelpWidth, column + 40)) << line;
    }
  }
}

TEST(Args, PointsFromANameToTheLongerOnesItBegins) {
  try {
    Args({"--robot", "demo"}, {{"robot-id", "ID", "the robot"}, {"timeout", "S", "seconds"}});
    ADD_FAILURE() << "--robot accepted";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "unknown option --robot (did you mean --robot-id?)");
  }
}

TEST(OptionsHelp, WrapsALongHelpUnderItsFirstLine) {
  const std::string help(30, 'x');
  const auto text = options_help({{"a", "", help + " " + help + " " + help + " " + help}, {"longer", "N", "short"}});
  const std::string column(14, ' ');  // "  --longer N" and two spaces
  EXPECT_EQ(text, "  --a" + column.substr(5) + help + " " + help + "\n" + column + help + " " + help + "\n" +
                      "  --longer N  short\n");
}

}  // namespace
}  // namespace saycan::cli
