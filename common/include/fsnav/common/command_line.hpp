#pragma once
// The command-line parser of fsnav's executables. Each declares its flags; an unknown flag, a
// flag without its value or a stray argument is an error that names it and lists the flags
// allowed, so a typo stops the process instead of being ignored. --help and -h are always known.
// A tool declares its commands too (`fsnav-spy echo TOPIC --count 5`): the command word, its
// operands and its own flags are checked the same way.
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsnav {

struct Flag {
  std::string name;                  // "--domain"
  std::string value_name;            // "N" in the usage; empty: a switch, which takes no value
  std::string help;                  // one line for --help
  std::vector<std::string> allowed;  // the values allowed; empty: any
};

// The exit status of a process whose command line cannot be run. A supervisor does not restart
// it: the same command line fails the same way.
constexpr int kUsageExitStatus = 2;

// A command line that cannot be run: main prints it and exits kUsageExitStatus.
class CommandLineError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// One command of a tool: `fsnav-spy echo TOPIC [--count N]`. A tool without command words
// (fsnav-map) has one command with no name.
struct Command {
  std::string name;                   // "echo"; empty: the tool takes no command word
  std::vector<std::string> operands;  // "TOPIC": the words it takes, in order, each required; a last "FILE..." takes one or more
  std::vector<Flag> flags;            // its own flags, beside the tool's; they come after the command word
  std::vector<std::string> required;  // the flags it cannot run without ("--out")
  std::string passed_on;              // "SERVICE_ARGS": what follows `--`, taken as it is; empty: `--` is refused
  std::string help;                   // one line in the usage
};

// A tool's whole command line.
struct Tool {
  std::string name;               // "fsnav-spy"
  std::vector<Flag> flags;        // the flags of every command, before or after the command word
  std::vector<Command> commands;  // in the usage's order
  std::string default_command;    // the command of a line that starts with a flag or is empty (fsnav-eval: run); empty: none
  std::string notes;              // after the flags in the usage
};

// What a number flag allows besides being a number.
enum class NumberRange { Any, ZeroOrMore, AboveZero };

class CommandLine {
 public:
  // Parses `args` (argv without the program's name) against `flags`. A flag given twice keeps
  // its last value. Throws CommandLineError for an unknown flag, a flag whose value is missing
  // (the end of the line, or a next argument that is itself a flag), a value not in the flag's
  // `allowed`, or an argument that is no flag.
  static CommandLine parse(const std::vector<Flag>& flags, const std::vector<std::string>& args);
  static CommandLine parse(const std::vector<Flag>& flags, int argc, char** argv);
  // Parses a tool's line: its flags, then a command word (or the default command), then that
  // command's operands and flags in any order. Beside the errors above, throws for an unknown or
  // missing command, a missing operand and a missing required flag; those last are not checked
  // when --help is given, which asks for the usage instead.
  static CommandLine parse(const Tool& tool, const std::vector<std::string>& args);

  bool help() const { return help_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  // The flag's value (a switch's is ""); nullopt when it was not given.
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  // Every value of a flag given more than once (fsnav-spy --topic A --topic B), in order.
  std::vector<std::string> values(const std::string& name) const;
  // The flag's value as a number; throws CommandLineError naming the flag, its text and what is
  // allowed when the text is not one, or not within the bounds.
  std::optional<long long> integer(const std::string& name, long long min, long long max) const;
  std::optional<double> number(const std::string& name, NumberRange range = NumberRange::Any) const;

  const std::string& command() const { return command_; }            // empty: a tool without command words
  const std::vector<std::string>& operands() const { return operands_; }
  const std::vector<std::string>& passed_on() const { return passed_on_; }  // after `--`

 private:
  bool help_ = false;
  std::map<std::string, std::vector<std::string>> values_;
  std::string command_;
  std::vector<std::string> operands_;
  std::vector<std::string> passed_on_;
};

// "--domain N, --config-dir DIR, ..., --help": what an error message lists.
std::string allowed_flags(const std::vector<Flag>& flags);

// "usage: PROGRAM [FLAGS]", a line per flag with its help, then `notes` (when not empty).
std::string usage_text(const std::string& program, const std::vector<Flag>& flags, const std::string& notes = "");

// "usage: TOOL [FLAGS] COMMAND ...", the commands, the tool's flags, each command's flags, the notes.
std::string usage_text(const Tool& tool);

// What a tool's main is: parses `args` against `tool`; --help prints the usage on `out` and
// returns 0; a CommandLineError, from the parse or from `body` reading the values, is printed on
// `err` and returns kUsageExitStatus; otherwise returns what `body` returns. So `body` reads every
// value before it starts anything, and a bad line never reaches DDS.
using ToolBody = std::function<int(const CommandLine&)>;
int run_tool(const Tool& tool, const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
             const ToolBody& body);
int run_tool(const Tool& tool, int argc, char** argv, const ToolBody& body);  // on stdout and stderr

}  // namespace fsnav
