// The shared command-line parser: what every executable accepts, and that each mistake is an
// error naming it with the flags allowed.
#include <gtest/gtest.h>

#include <climits>
#include <sstream>
#include <string>
#include <vector>

#include "fsnav/common/command_line.hpp"

namespace {

using fsnav::CommandLine;
using fsnav::CommandLineError;
using fsnav::Flag;

const std::vector<Flag> kFlags{
    {"--domain", "N", "the DDS domain"},
    {"--mode", "NAME", "the mode", {"fast", "slow"}},
    {"--verbose", "", "say more"},
};

// The message of the CommandLineError `read` throws; "" when it throws none.
template <class Read>
std::string message_of(const Read& read) {
  try {
    read();
  } catch (const CommandLineError& e) {
    return e.what();
  }
  return "";
}

std::string error_of(const std::vector<std::string>& args) {
  return message_of([&] { CommandLine::parse(kFlags, args); });
}

TEST(CommandLine, FlagsValuesAndSwitchesAreRead) {
  const CommandLine line = CommandLine::parse(kFlags, {"--domain", "7", "--verbose", "--mode", "slow"});
  EXPECT_EQ(line.value("--domain"), "7");
  EXPECT_EQ(line.value("--mode"), "slow");
  EXPECT_TRUE(line.has("--verbose"));
  EXPECT_EQ(line.value("--verbose"), "");
  EXPECT_FALSE(line.help());
}

TEST(CommandLine, AFlagNotGivenHasNoValue) {
  const CommandLine line = CommandLine::parse(kFlags, std::vector<std::string>{});
  EXPECT_FALSE(line.has("--domain"));
  EXPECT_EQ(line.value("--domain"), std::nullopt);
  EXPECT_EQ(line.value_or("--domain", "0"), "0");
}

TEST(CommandLine, TheLastValueWins) {
  EXPECT_EQ(CommandLine::parse(kFlags, {"--domain", "1", "--domain", "2"}).value("--domain"), "2");
}

TEST(CommandLine, AValueMayBeEmptyOrStartWithOneDash) {
  EXPECT_EQ(CommandLine::parse(kFlags, {"--domain", ""}).value("--domain"), "");
  EXPECT_EQ(CommandLine::parse(kFlags, {"--domain", "-3"}).value("--domain"), "-3");
}

TEST(CommandLine, AnUnknownFlagIsNamedWithTheFlagsAllowed) {
  const std::string message = error_of({"--domain", "1", "--bogus-flag"});
  EXPECT_NE(message.find("unknown flag '--bogus-flag'"), std::string::npos) << message;
  EXPECT_NE(message.find("--domain N, --mode NAME, --verbose, --help"), std::string::npos) << message;
  EXPECT_NE(error_of({"-x"}).find("unknown flag '-x'"), std::string::npos);
}

TEST(CommandLine, AMissingValueIsNamed) {
  const std::string message = error_of({"--domain"});
  EXPECT_NE(message.find("--domain needs a value"), std::string::npos) << message;
}

TEST(CommandLine, AFlagIsNotTakenAsTheValueOfTheOneBefore) {
  const std::string message = error_of({"--domain", "--verbose"});
  EXPECT_NE(message.find("--domain needs a value"), std::string::npos) << message;
}

TEST(CommandLine, AStrayArgumentIsNamed) {
  const std::string message = error_of({"--verbose", "stray"});
  EXPECT_NE(message.find("unexpected argument 'stray'"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed flags: "), std::string::npos) << message;
  // A switch takes no value: what follows it is an argument of its own.
  EXPECT_NE(error_of({"--verbose", "yes"}).find("'yes'"), std::string::npos);
}

TEST(CommandLine, OnlyAllowedValuesAreTaken) {
  EXPECT_EQ(CommandLine::parse(kFlags, {"--mode", "fast"}).value("--mode"), "fast");
  const std::string message = error_of({"--mode", "medium"});
  EXPECT_NE(message.find("--mode 'medium'"), std::string::npos) << message;
  EXPECT_NE(message.find("fast, slow"), std::string::npos) << message;
}

TEST(CommandLine, HelpAndHAskForTheUsage) {
  EXPECT_TRUE(CommandLine::parse(kFlags, {"--help"}).help());
  EXPECT_TRUE(CommandLine::parse(kFlags, {"-h"}).help());
  EXPECT_TRUE(CommandLine::parse(kFlags, {"--domain", "3", "-h"}).help());
}

TEST(CommandLine, ArgvWithoutArgumentsIsEmpty) {
  char program[] = "prog";
  char* argv[] = {program, nullptr};
  EXPECT_FALSE(CommandLine::parse(kFlags, 1, argv).has("--domain"));
}

TEST(CommandLine, TheUsageListsEveryFlagWithItsHelpAndValues) {
  const std::string usage = fsnav::usage_text("prog", kFlags, "Notes here.");
  EXPECT_EQ(usage.rfind("usage: prog [FLAGS]\n", 0), 0u) << usage;
  EXPECT_NE(usage.find("--domain N"), std::string::npos) << usage;
  EXPECT_NE(usage.find("the mode (fast, slow)"), std::string::npos) << usage;
  EXPECT_NE(usage.find("--help, -h"), std::string::npos) << usage;
  EXPECT_NE(usage.find("\nNotes here.\n"), std::string::npos) << usage;
}

// ---------------------------------------------------------------- a tool's commands

using fsnav::Command;
using fsnav::NumberRange;
using fsnav::Tool;

const Tool kTool{
    .name = "spy",
    .flags = {{"--domain", "N", "the DDS domain"}},
    .commands = {Command{.name = "list", .flags = {{"--json", "", "as JSON"}}, .help = "what is there"},
                 Command{.name = "echo", .operands = {"TOPIC"}, .flags = {{"--count", "N", "stop after N"}}},
                 Command{.name = "merge", .operands = {"FILE..."}, .flags = {{"--out", "FILE", "the merged file"}},
                         .required = {"--out"}},
                 Command{.name = "launch", .passed_on = "SERVICE_ARGS"}},
};

std::string tool_error_of(const Tool& tool, const std::vector<std::string>& args) {
  return message_of([&] { CommandLine::parse(tool, args); });
}

TEST(ToolCommandLine, TheCommandItsOperandsAndFlagsAreRead) {
  const CommandLine line = CommandLine::parse(kTool, {"--domain", "3", "echo", "fsnav/a", "--count", "2"});
  EXPECT_EQ(line.command(), "echo");
  EXPECT_EQ(line.operands(), std::vector<std::string>{"fsnav/a"});
  EXPECT_EQ(line.value("--domain"), "3");
  EXPECT_EQ(line.value("--count"), "2");
  // The tool's flags may follow the command word too; operands and flags mix.
  const CommandLine after = CommandLine::parse(kTool, {"echo", "--count", "2", "fsnav/a", "--domain", "4"});
  EXPECT_EQ(after.operands(), std::vector<std::string>{"fsnav/a"});
  EXPECT_EQ(after.value("--domain"), "4");
}

TEST(ToolCommandLine, AnUnknownOrMissingCommandIsNamedWithTheCommandsAllowed) {
  EXPECT_NE(tool_error_of(kTool, {"bogus"}).find("unknown command 'bogus'; allowed commands: list, echo, merge, launch"),
            std::string::npos)
      << tool_error_of(kTool, {"bogus"});
  EXPECT_NE(tool_error_of(kTool, {"--domain", "3"}).find("missing command; allowed commands: list"), std::string::npos);
}

TEST(ToolCommandLine, ACommandsFlagIsItsOwn) {
  const std::string message = tool_error_of(kTool, {"list", "--count", "2"});
  EXPECT_NE(message.find("list: unknown flag '--count'; allowed flags: --domain N, --json, --help"), std::string::npos)
      << message;
  const std::string before = tool_error_of(kTool, {"--json", "list"});
  EXPECT_NE(before.find("flag '--json' of list goes after the command word"), std::string::npos) << before;
}

TEST(ToolCommandLine, OperandsAreCountedAndRequiredFlagsChecked) {
  EXPECT_NE(tool_error_of(kTool, {"echo"}).find("echo: missing TOPIC"), std::string::npos);
  const std::string extra = tool_error_of(kTool, {"echo", "a", "b"});
  EXPECT_NE(extra.find("echo: unexpected argument 'b'"), std::string::npos) << extra;
  EXPECT_NE(extra.find("(echo takes TOPIC)"), std::string::npos) << extra;
  EXPECT_NE(tool_error_of(kTool, {"merge", "--out", "m"}).find("merge: missing FILE..."), std::string::npos);
  EXPECT_NE(tool_error_of(kTool, {"merge", "a"}).find("merge: missing --out FILE"), std::string::npos);
  EXPECT_EQ(CommandLine::parse(kTool, {"merge", "a", "b", "--out", "m"}).operands(),
            (std::vector<std::string>{"a", "b"}));
  // --help asks for the usage: what is missing is not an error then.
  EXPECT_TRUE(CommandLine::parse(kTool, {"merge", "--help"}).help());
  EXPECT_TRUE(CommandLine::parse(kTool, {"-h"}).help());
}

TEST(ToolCommandLine, DoubleDashPassesTheRestOnOnlyWhereTheCommandTakesIt) {
  const CommandLine line = CommandLine::parse(kTool, {"launch", "--domain", "1", "--", "--bogus", "x"});
  EXPECT_EQ(line.passed_on(), (std::vector<std::string>{"--bogus", "x"}));
  EXPECT_NE(tool_error_of(kTool, {"list", "--"}).find("unknown flag '--'"), std::string::npos);
}

TEST(ToolCommandLine, ALineStartingWithAFlagIsTheDefaultCommands) {
  Tool eval = kTool;
  eval.default_command = "echo";
  EXPECT_EQ(CommandLine::parse(eval, {"--count", "1", "t"}).command(), "echo");
  EXPECT_EQ(CommandLine::parse(eval, {"list", "--json"}).command(), "list");
}

TEST(ToolCommandLine, AToolWithoutCommandWordsTakesItsOperandsAnywhere) {
  const Tool map{.name = "map",
                 .commands = {Command{.operands = {"LOG"}, .flags = {{"--out", "PNG", "the picture"}},
                                      .required = {"--out"}}}};
  const CommandLine line = CommandLine::parse(map, {"--out", "m.png", "logs"});
  EXPECT_EQ(line.command(), "");
  EXPECT_EQ(line.operands(), std::vector<std::string>{"logs"});
  EXPECT_NE(tool_error_of(map, {}).find("missing LOG"), std::string::npos);
  EXPECT_NE(tool_error_of(map, {"logs"}).find("missing --out PNG"), std::string::npos);
  const std::string usage = fsnav::usage_text(map);
  EXPECT_EQ(usage.rfind("usage: map LOG [FLAGS]\n", 0), 0u) << usage;
  EXPECT_NE(usage.find("the picture (required)"), std::string::npos) << usage;
}

TEST(ToolCommandLine, ARepeatedFlagKeepsEveryValue) {
  const Tool tool{.name = "t", .flags = {{"--topic", "NAME", "a topic"}}, .commands = {Command{}}};
  const CommandLine line = CommandLine::parse(tool, {"--topic", "a", "--topic", "b"});
  EXPECT_EQ(line.values("--topic"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(line.value("--topic"), "b");
  EXPECT_TRUE(line.values("--other").empty());
}

TEST(ToolCommandLine, NumbersAreCheckedWithTheFlagAndTheRangeNamed) {
  const CommandLine line = CommandLine::parse(kFlags, {"--domain", "7"});
  EXPECT_EQ(line.integer("--domain", 0, 230), 7);
  EXPECT_EQ(line.number("--domain", NumberRange::AboveZero), 7.0);
  EXPECT_EQ(CommandLine::parse(kFlags, std::vector<std::string>{}).integer("--domain", 0, 230), std::nullopt);
  auto integer_error = [](const std::string& text, long long min, long long max) {
    return message_of([&] { CommandLine::parse(kFlags, {"--domain", text}).integer("--domain", min, max); });
  };
  EXPECT_EQ(integer_error("231", 0, 230), "--domain '231': allowed values are integers in [0, 230]");
  EXPECT_EQ(integer_error("7x", 1, LLONG_MAX), "--domain '7x': allowed values are integers >= 1");
  EXPECT_EQ(integer_error("", LLONG_MIN, LLONG_MAX), "--domain '': allowed values are integers");
  auto number_error = [](const std::string& text, NumberRange range) {
    return message_of([&] { CommandLine::parse(kFlags, {"--domain", text}).number("--domain", range); });
  };
  EXPECT_EQ(number_error("soon", NumberRange::Any), "--domain 'soon': allowed values are numbers");
  EXPECT_EQ(number_error("-0.5", NumberRange::ZeroOrMore), "--domain '-0.5': allowed values are numbers >= 0");
  EXPECT_EQ(number_error("0", NumberRange::AboveZero), "--domain '0': allowed values are numbers > 0");
  EXPECT_EQ(number_error("0", NumberRange::ZeroOrMore), "");
}

TEST(ToolCommandLine, TheUsageListsTheCommandsAndEachOnesFlags) {
  const std::string usage = fsnav::usage_text(kTool);
  EXPECT_EQ(usage.rfind("usage: spy [FLAGS] COMMAND [FLAGS]\n", 0), 0u) << usage;
  EXPECT_NE(usage.find("\ncommands:\n"), std::string::npos) << usage;
  EXPECT_NE(usage.find("  echo TOPIC"), std::string::npos) << usage;
  EXPECT_NE(usage.find("  launch [-- SERVICE_ARGS]"), std::string::npos) << usage;
  EXPECT_NE(usage.find("\nflags of every command:\n  --domain N"), std::string::npos) << usage;
  EXPECT_NE(usage.find("\nlist flags:\n  --json"), std::string::npos) << usage;
  EXPECT_NE(usage.find("the merged file (required)"), std::string::npos) << usage;
}

TEST(ToolCommandLine, RunToolAnswersHelpAndErrorsBeforeTheBody) {
  int ran = 0;
  const auto body = [&](const CommandLine& line) {
    ++ran;
    return static_cast<int>(line.integer("--count", 0, 9).value_or(0));
  };
  std::ostringstream out, err;
  EXPECT_EQ(fsnav::run_tool(kTool, {"--help"}, out, err, body), 0);
  EXPECT_EQ(out.str(), fsnav::usage_text(kTool));
  EXPECT_EQ(fsnav::run_tool(kTool, {"echo"}, out, err, body), fsnav::kUsageExitStatus);
  EXPECT_EQ(ran, 0);
  EXPECT_NE(err.str().find("spy: echo: missing TOPIC\n(spy --help prints the usage)"), std::string::npos) << err.str();
  EXPECT_EQ(fsnav::run_tool(kTool, {"echo", "t", "--count", "3"}, out, err, body), 3);
  // A value the body finds bad is a usage error too.
  EXPECT_EQ(fsnav::run_tool(kTool, {"echo", "t", "--count", "30"}, out, err, body), fsnav::kUsageExitStatus);
  EXPECT_NE(err.str().find("--count '30'"), std::string::npos) << err.str();
}

}  // namespace
