#include "fsnav/common/command_line.hpp"

#include <algorithm>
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

std::string value_of(const Flag& flag, const std::vector<std::string>& args, size_t& i) {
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
    if (arg == "--help" || arg == "-h") {
      line.help_ = true;
      continue;
    }
    const Flag* flag = find_flag(flags, arg);
    if (!flag) {
      const bool dashed = arg.size() > 1 && arg[0] == '-';
      const std::string what = dashed ? "unknown flag '" : "unexpected argument '";
      throw CommandLineError(what + arg + "'; allowed flags: " + allowed_flags(flags));
    }
    line.values_[flag->name] = flag->value_name.empty() ? "" : value_of(*flag, args, i);
  }
  return line;
}

CommandLine CommandLine::parse(const std::vector<Flag>& flags, int argc, char** argv) {
  return parse(flags, argc > 1 ? std::vector<std::string>(argv + 1, argv + argc) : std::vector<std::string>{});
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string CommandLine::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

std::string allowed_flags(const std::vector<Flag>& flags) {
  std::vector<std::string> names;
  for (const Flag& f : flags) names.push_back(spelled(f));
  names.push_back(kHelp.name);
  return joined(names);
}

std::string usage_text(const std::string& program, const std::vector<Flag>& flags, const std::string& notes) {
  std::vector<std::pair<std::string, std::string>> rows;  // what is typed, what it does
  for (const Flag& f : flags) {
    rows.emplace_back(spelled(f), f.help + (f.allowed.empty() ? "" : " (" + joined(f.allowed) + ")"));
  }
  rows.emplace_back(kHelp.name + ", -h", kHelp.help);
  size_t width = 0;
  for (const auto& row : rows) width = std::max(width, row.first.size());
  std::ostringstream out;
  out << "usage: " << program << " [FLAGS]\n";
  for (const auto& [typed, help] : rows) {
    out << "  " << typed << std::string(width + 2 - typed.size(), ' ') << help << "\n";
  }
  if (!notes.empty()) out << "\n" << notes << (notes.back() == '\n' ? "" : "\n");
  return out.str();
}

}  // namespace fsnav
