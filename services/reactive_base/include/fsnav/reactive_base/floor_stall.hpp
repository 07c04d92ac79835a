#pragma once
// When a floor stalls: the test behind the floor-stall trigger (docs/reactive_base.md, "Floors").

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/floor_state.hpp"

namespace fsnav::reactive_base {

// Why the floor `f` stalls, or None. The gain and value tests need a full window of steps on
// the floor, so a floor just arrived on is given its opening scan and first rooms. The value
// test applies only while a known floor has not been visited (`unvisited_floor_known`): a
// floor without a cue is left for one that may have it, and once every known floor has been
// seen, none is known to be better, so only the gain and the frontiers decide.
FloorStallCause floor_stall_cause(const FloorState& f, const TriggerConfig& config, bool unvisited_floor_known);

// Some frontier of `f` has a value at the no-cue level (`floor_stall_value_below`) or above; never
// while the value rule is off.
bool shows_cue(const FloorState& f, const TriggerConfig& config);

// A stall by gain or frontiers: the floor gave up, and nothing draws the robot back to it.
bool gave_up(FloorStallCause cause);

const char* to_string(FloorStallCause cause);

}  // namespace fsnav::reactive_base
