#pragma once
// Editing a test's (or a bench's) copy of the production config. The copy is what the processes
// under test read, so a pattern that no longer matches must stop the caller: it would otherwise
// measure or test other settings than it says.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fsnav::testing {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replaces the first match of `pattern` in `file`; false, leaving the file as it was, when
// nothing matches.
inline bool replace_first(const std::filesystem::path& file, const std::string& pattern,
                          const std::string& replacement) {
  const std::string text = read_text(file);
  const std::string edited =
      std::regex_replace(text, std::regex(pattern), replacement, std::regex_constants::format_first_only);
  if (edited == text) return false;
  std::ofstream(file) << edited;
  return true;
}

}  // namespace fsnav::testing
