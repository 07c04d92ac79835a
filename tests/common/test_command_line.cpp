// The shared command-line parser: what every executable accepts, and that each mistake is an
// error naming it with the flags allowed.
#include <gtest/gtest.h>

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

std::string error_of(const std::vector<std::string>& args) {
  try {
    CommandLine::parse(kFlags, args);
  } catch (const CommandLineError& e) {
    return e.what();
  }
  return "";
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

}  // namespace
