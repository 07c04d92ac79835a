#include "fsnav/spy/fsnav_idl.hpp"

#include <cctype>

namespace fsnav::spy {

namespace {

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

bool idl_defines_struct(std::string_view type) {
  constexpr std::string_view kModule = "fsnav::msg::";
  if (type.substr(0, kModule.size()) != kModule) return false;
  const std::string_view name = type.substr(kModule.size());
  if (name.empty()) return false;
  for (const char c : name)
    if (!is_identifier_char(c)) return false;
  // "struct <name>" followed by whitespace or "{": not a longer name that starts the same.
  const std::string_view idl = fsnav_idl();
  const std::string needle = "struct " + std::string(name);
  for (size_t at = idl.find(needle); at != std::string_view::npos; at = idl.find(needle, at + 1)) {
    const size_t end = at + needle.size();
    const bool starts_word = at == 0 || !is_identifier_char(idl[at - 1]);
    if (starts_word && end < idl.size() && !is_identifier_char(idl[end])) return true;
  }
  return false;
}

}  // namespace fsnav::spy
