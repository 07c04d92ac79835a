#pragma once
// The shipped configuration (config/reactive_base.yaml), loaded once: the parts are tested
// with the values the base runs with.
#include <fstream>
#include <iterator>
#include <string>

#include "fsnav/common/config.hpp"
#include "fsnav/reactive_base/config.hpp"

namespace fsnav::reactive_base::testing {

inline const ReactiveConfig& shipped_config() {
  static const ReactiveConfig shipped =
      load_reactive_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml"));
  return shipped;
}

// The shipped file with `shipped` (a line's text, which must be in it) replaced by
// `replacement`: the error loading it names, or "" when it loads.
inline std::string refusal_with(const std::string& shipped, const std::string& replacement) {
  std::ifstream in(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(shipped);
  if (at == std::string::npos) return "the shipped file has no '" + shipped + "'";
  text.replace(at, shipped.size(), replacement);
  try {
    load_reactive_config(Config::parse(text, "reactive_base.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace fsnav::reactive_base::testing
