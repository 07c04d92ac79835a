#pragma once
// When a floor stalls: the test behind the floor-stall trigger (docs/reactive_base.md, "Floors").

#include "fsnav/reactive/config.hpp"
#include "fsnav/reactive/floor_state.hpp"

namespace fsnav::reactive {

enum class FloorStallCause {
  None,
  NoFrontier,  // nothing left to explore
  NoGain,      // the last window of steps uncovered less than one small room
  NoValue,     // a window of steps on the floor, and no frontier's value above the no-cue level
};

// Why the floor `f` stalls, or None. The gain and value tests need a full window of steps on
// the floor, so a floor just arrived on is given its opening scan and first rooms.
FloorStallCause floor_stall_cause(const FloorState& f, const TriggerConfig& config);

const char* to_string(FloorStallCause cause);

}  // namespace fsnav::reactive
