#include "fsnav/reactive_base/floor_stall.hpp"

#include <algorithm>

namespace fsnav::reactive_base {

FloorStallCause floor_stall_cause(const FloorState& f, const TriggerConfig& config, bool unvisited_floor_known) {
  if (f.frontiers.empty()) return FloorStallCause::NoFrontier;
  if (static_cast<int>(f.explored_history.size()) < config.floor_stall_window) return FloorStallCause::None;
  // Frontiers left, but staying yields less than the opening scan of a floor not explored yet.
  if (f.explored_history.back() - f.explored_history.front() < config.floor_stall_min_gain_m2) {
    return FloorStallCause::NoGain;
  }
  if (config.floor_stall_value_below <= 0) return FloorStallCause::None;  // the value rule is off
  if (!unvisited_floor_known) return FloorStallCause::None;
  // Frontiers left and area still coming, but none of them shows a cue of the goal: a large
  // floor would otherwise hold the robot until the step limit.
  return shows_cue(f, config) ? FloorStallCause::None : FloorStallCause::NoValue;
}

bool shows_cue(const FloorState& f, const TriggerConfig& config) {
  if (config.floor_stall_value_below <= 0) return false;  // the value rule is off: no frontier reads as a cue
  return std::any_of(f.frontiers.begin(), f.frontiers.end(),
                     [&](const Frontier& fr) { return fr.value >= config.floor_stall_value_below; });
}

bool gave_up(FloorStallCause cause) {
  return cause == FloorStallCause::NoFrontier || cause == FloorStallCause::NoGain;
}

const char* to_string(FloorStallCause cause) {
  switch (cause) {
    case FloorStallCause::None: return "none";
    case FloorStallCause::NoFrontier: return "no frontier";
    case FloorStallCause::NoGain: return "no gain";
    case FloorStallCause::NoValue: return "no value";
  }
  return "?";
}

}  // namespace fsnav::reactive_base
