#pragma once
// The shipped configuration (config/reactive_base.yaml), loaded once: the parts are tested
// with the values the base runs with.
#include <string>

#include "fsnav/common/config.hpp"
#include "fsnav/reactive_base/config.hpp"

namespace fsnav::reactive_base::testing {

inline const ReactiveConfig& shipped_config() {
  static const ReactiveConfig shipped =
      load_reactive_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml"));
  return shipped;
}

}  // namespace fsnav::reactive_base::testing
