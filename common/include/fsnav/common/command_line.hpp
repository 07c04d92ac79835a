#pragma once
// The command-line parser of fsnav's executables. Each declares its flags; an unknown flag, a
// flag without its value or a stray argument is an error that names it and lists the flags
// allowed, so a typo stops the process instead of being ignored. --help and -h are always known.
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

class CommandLine {
 public:
  // Parses `args` (argv without the program's name) against `flags`. A flag given twice keeps
  // its last value. Throws CommandLineError for an unknown flag, a flag whose value is missing
  // (the end of the line, or a next argument that is itself a flag), a value not in the flag's
  // `allowed`, or an argument that is no flag.
  static CommandLine parse(const std::vector<Flag>& flags, const std::vector<std::string>& args);
  static CommandLine parse(const std::vector<Flag>& flags, int argc, char** argv);

  bool help() const { return help_; }
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  // The flag's value (a switch's is ""); nullopt when it was not given.
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;

 private:
  bool help_ = false;
  std::map<std::string, std::string> values_;
};

// "--domain N, --config-dir DIR, ..., --help": what an error message lists.
std::string allowed_flags(const std::vector<Flag>& flags);

// "usage: PROGRAM [FLAGS]", a line per flag with its help, then `notes` (when not empty).
std::string usage_text(const std::string& program, const std::vector<Flag>& flags, const std::string& notes = "");

}  // namespace fsnav
