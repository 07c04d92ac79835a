#include "fsnav/common/command_line.hpp"

#include <algorithm>
#include <climits>
#include <iostream>
#include <sstream>
#include <utility>

namespace fsnav {

namespace {

const Flag kHelp{"--help", "", "print this and exit"};

// "--domain N", or the name alone for a switch.
std::string spelled(const Flag& flag) {
  return flag.value_name.empty() ? flag.name : flag.name + " " + flag.value_name;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

const Flag* find_flag(const std::vector<Flag>& flags, const std::string& name) {
  const auto it = std::find_if(flags.begin(), flags.end(), [&](const Flag& f) { return f.name == name; });
  return it == flags.end() ? nullptr : &*it;
}

// A value may start with one dash (--tilt -0.3); two dashes start a flag.
bool looks_like_flag(const std::string& arg) { return arg.rfind("--", 0) == 0; }

bool is_help(const std::string& arg) { return arg == "--help" || arg == "-h"; }

// Where no value is expected, anything that starts with a dash is meant as a flag.
bool dashed(const std::string& arg) { return arg.size() > 1 && arg[0] == '-'; }

std::string not_a_flag(const std::string& arg) {
  return (dashed(arg) ? "unknown flag '" : "unexpected argument '") + arg + "'";
}

std::string command_names(const Tool& tool) {
  std::vector<std::string> names;
  for (const Command& c : tool.commands) names.push_back(c.name);
  return joined(names);
}

const Command& command_named(const Tool& tool, const std::string& name) {
  for (const Command& c : tool.commands)
    if (c.name == name) return c;
  throw CommandLineError("unknown command '" + name + "'; allowed commands: " + command_names(tool));
}

// A command's flag before the command word says where it goes: a typo and a flag out of place
// are different mistakes.
std::string misplaced_flag(const Tool& tool, const std::string& arg) {
  std::vector<std::string> owners;
  for (const Command& c : tool.commands)
    if (find_flag(c.flags, arg)) owners.push_back(c.name);
  const std::string allowed = "; allowed flags before the command: " + allowed_flags(tool.flags);
  if (owners.empty()) return not_a_flag(arg) + allowed;
  return "flag '" + arg + "' of " + joined(owners) + " goes after the command word" + allowed;
}

// " (echo takes TOPIC)": what else the command would have taken.
std::string operands_taken(const Command& command) {
  std::string words;
  for (const auto& operand : command.operands) words += " " + operand;
  if (!command.passed_on.empty()) words += " -- " + command.passed_on;
  if (words.empty()) return command.name.empty() ? "" : " (" + command.name + " takes no other arguments)";
  return " (" + (command.name.empty() ? std::string("it takes") : command.name + " takes") + words + ")";
}

// The value after args[i] (i moves past it); a switch's is "".
std::string value_of(const Flag& flag, const std::vector<std::string>& args, size_t& i) {
  if (flag.value_name.empty()) return "";
  if (i + 1 >= args.size() || looks_like_flag(args[i + 1])) {
    throw CommandLineError(flag.name + " needs a value (" + spelled(flag) + ")");
  }
  const std::string& value = args[++i];
  if (!flag.allowed.empty() && std::find(flag.allowed.begin(), flag.allowed.end(), value) == flag.allowed.end()) {
    throw CommandLineError(flag.name + " '" + value + "': allowed values are " + joined(flag.allowed));
  }
  return value;
}

}  // namespace

CommandLine CommandLine::parse(const std::vector<Flag>& flags, const std::vector<std::string>& args) {
  CommandLine line;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (is_help(arg)) {
      line.help_ = true;
      continue;
    }
    const Flag* flag = find_flag(flags, arg);
    if (!flag) throw CommandLineError(not_a_flag(arg) + "; allowed flags: " + allowed_flags(flags));
    line.values_[flag->name].push_back(value_of(*flag, args, i));
  }
  return line;
}

CommandLine CommandLine::parse(const Tool& tool, const std::vector<std::string>& args) {
  CommandLine line;
  size_t i = 0;
  // The tool's flags, up to the command word; a line that starts with another flag is the
  // default command's.
  const Command* command = tool.commands.size() == 1 && tool.commands[0].name.empty() ? &tool.commands[0] : nullptr;
  for (; !command && i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (is_help(arg)) {
      line.help_ = true;
    } else if (const Flag* flag = find_flag(tool.flags, arg)) {
      line.values_[flag->name].push_back(value_of(*flag, args, i));
    } else if (!dashed(arg)) {
      command = &command_named(tool, arg);
    } else if (!tool.default_command.empty()) {
      command = &command_named(tool, tool.default_command);
      break;  // this flag is the default command's
    } else {
      throw CommandLineError(misplaced_flag(tool, arg));
    }
  }
  if (!command && !tool.default_command.empty()) command = &command_named(tool, tool.default_command);
  if (!command) {
    if (line.help_) return line;
    throw CommandLineError("missing command; allowed commands: " + command_names(tool));
  }
  line.command_ = command->name;
  std::vector<Flag> flags = tool.flags;
  flags.insert(flags.end(), command->flags.begin(), command->flags.end());
  // A command's errors name it: "echo: missing TOPIC".
  const std::string where = command->name.empty() ? "" : command->name + ": ";
  const bool variadic = !command->operands.empty() && command->operands.back().ends_with("...");
  for (; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (is_help(arg)) {
      line.help_ = true;
    } else if (arg == "--" && !command->passed_on.empty()) {
      line.passed_on_.assign(args.begin() + static_cast<long>(i) + 1, args.end());
      break;
    } else if (const Flag* flag = find_flag(flags, arg)) {
      line.values_[flag->name].push_back(value_of(*flag, args, i));
    } else if (!dashed(arg) && (line.operands_.size() < command->operands.size() || variadic)) {
      line.operands_.push_back(arg);
    } else {
      const std::string taken = dashed(arg) ? "" : operands_taken(*command);
      throw CommandLineError(where + not_a_flag(arg) + taken + "; allowed flags: " + allowed_flags(flags));
    }
  }
  if (line.help_) return line;
  if (line.operands_.size() < command->operands.size())
    throw CommandLineError(where + "missing " + command->operands[line.operands_.size()]);
  for (const std::string& name : command->required) {
    const Flag* flag = find_flag(flags, name);
    if (!line.has(name)) throw CommandLineError(where + "missing " + (flag ? spelled(*flag) : name));
  }
  return line;
}

CommandLine CommandLine::parse(const std::vector<Flag>& flags, int argc, char** argv) {
  return parse(flags, argc > 1 ? std::vector<std::string>(argv + 1, argv + argc) : std::vector<std::string>{});
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second.back();  // given twice, the last value wins
}

std::string CommandLine::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

std::vector<std::string> CommandLine::values(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<long long> CommandLine::integer(const std::string& name, long long min, long long max) const {
  const auto text = value(name);
  if (!text) return std::nullopt;
  size_t used = 0;
  long long number = 0;
  try {
    number = std::stoll(*text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text->size() || number < min || number > max) {
    std::string bounds;
    if (min > LLONG_MIN && max < LLONG_MAX) bounds = " in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    else if (min > LLONG_MIN) bounds = " >= " + std::to_string(min);
    else if (max < LLONG_MAX) bounds = " <= " + std::to_string(max);
    throw CommandLineError(name + " '" + *text + "': allowed values are integers" + bounds);
  }
  return number;
}

std::optional<double> CommandLine::number(const std::string& name, NumberRange range) const {
  const auto text = value(name);
  if (!text) return std::nullopt;
  size_t used = 0;
  double number = 0;
  try {
    number = std::stod(*text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const bool in_range = range == NumberRange::Any || (range == NumberRange::ZeroOrMore && number >= 0) ||
                        (range == NumberRange::AboveZero && number > 0);
  if (used == 0 || used != text->size() || !in_range) {
    const char* bounds = range == NumberRange::ZeroOrMore ? " >= 0" : range == NumberRange::AboveZero ? " > 0" : "";
    throw CommandLineError(name + " '" + *text + "': allowed values are numbers" + bounds);
  }
  return number;
}

std::string allowed_flags(const std::vector<Flag>& flags) {
  std::vector<std::string> names;
  for (const Flag& f : flags) names.push_back(spelled(f));
  names.push_back(kHelp.name);
  return joined(names);
}

namespace {

using Rows = std::vector<std::pair<std::string, std::string>>;  // what is typed, what it does

void add_flag_rows(Rows& rows, const std::vector<Flag>& flags, const std::vector<std::string>& required = {}) {
  for (const Flag& f : flags) {
    const bool needed = std::find(required.begin(), required.end(), f.name) != required.end();
    rows.emplace_back(spelled(f), f.help + (f.allowed.empty() ? "" : " (" + joined(f.allowed) + ")") +
                                      (needed ? " (required)" : ""));
  }
}

// The usage's sections, each a title (none for the first) and its rows, aligned as one table.
std::string usage_of(const std::string& first_line, const std::vector<std::pair<std::string, Rows>>& sections,
                     const std::string& notes) {
  size_t width = 0;
  for (const auto& section : sections)
    for (const auto& row : section.second) width = std::max(width, row.first.size());
  std::ostringstream out;
  out << "usage: " << first_line << "\n";
  for (const auto& [title, rows] : sections) {
    if (!title.empty()) out << title << ":\n";
    for (const auto& [typed, help] : rows) out << "  " << typed << std::string(width + 2 - typed.size(), ' ') << help << "\n";
  }
  if (!notes.empty()) out << "\n" << notes << (notes.back() == '\n' ? "" : "\n");
  return out.str();
}

// "echo TOPIC", "launch [-- SERVICE_ARGS]"; a tool's flags go between the two when it has no commands.
std::string with_operands(const Command& command, const std::string& flags = "") {
  std::string typed = command.name;
  for (const auto& operand : command.operands) typed += (typed.empty() ? "" : " ") + operand;
  typed += flags;
  if (!command.passed_on.empty()) typed += (typed.empty() ? "" : " ") + std::string("[-- ") + command.passed_on + "]";
  return typed;
}

}  // namespace

std::string usage_text(const std::string& program, const std::vector<Flag>& flags, const std::string& notes) {
  Rows rows;
  add_flag_rows(rows, flags);
  rows.emplace_back(kHelp.name + ", -h", kHelp.help);
  return usage_of(program + " [FLAGS]", {{"", rows}}, notes);
}

std::string usage_text(const Tool& tool) {
  Rows tool_flags;
  add_flag_rows(tool_flags, tool.flags);
  tool_flags.emplace_back(kHelp.name + ", -h", kHelp.help);
  if (tool.commands.size() == 1 && tool.commands[0].name.empty()) {
    const Command& only = tool.commands[0];
    Rows rows;
    add_flag_rows(rows, only.flags, only.required);
    rows.insert(rows.end(), tool_flags.begin(), tool_flags.end());
    return usage_of(tool.name + " " + with_operands(only, only.operands.empty() ? "[FLAGS]" : " [FLAGS]"), {{"", rows}},
                    tool.notes);
  }
  std::vector<std::pair<std::string, Rows>> sections;
  Rows commands;
  for (const Command& c : tool.commands) commands.emplace_back(with_operands(c), c.help);
  const std::string default_note = tool.default_command.empty() ? "" : " (" + tool.default_command + " when none is given)";
  sections.emplace_back("commands" + default_note, commands);
  sections.emplace_back("flags of every command", tool_flags);
  for (const Command& c : tool.commands) {
    if (c.flags.empty()) continue;
    Rows rows;
    add_flag_rows(rows, c.flags, c.required);
    sections.emplace_back(c.name + " flags", rows);
  }
  const std::string command_word = tool.default_command.empty() ? "COMMAND" : "[COMMAND]";
  return usage_of(tool.name + (tool.flags.empty() ? " " : " [FLAGS] ") + command_word + " [FLAGS]", sections, tool.notes);
}

int run_tool(const Tool& tool, const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
             const ToolBody& body) {
  try {
    const CommandLine line = CommandLine::parse(tool, args);
    if (line.help()) {
      out << usage_text(tool);
      return 0;
    }
    return body(line);
  } catch (const CommandLineError& e) {
    err << tool.name << ": " << e.what() << "\n(" << tool.name << " --help prints the usage)\n";
    return kUsageExitStatus;
  }
}

int run_tool(const Tool& tool, int argc, char** argv, const ToolBody& body) {
  return run_tool(tool, argc > 1 ? std::vector<std::string>(argv + 1, argv + argc) : std::vector<std::string>{},
                  std::cout, std::cerr, body);
}

}  // namespace fsnav
