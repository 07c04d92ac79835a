#pragma once
// Everything the base keeps per floor: maps, frontiers and the floor's exploration record.
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/frontiers.hpp"
#include "fsnav/reactive_base/object_map.hpp"
#include "fsnav/reactive_base/occupancy_map.hpp"
#include "fsnav/reactive_base/searched_map.hpp"
#include "fsnav/reactive_base/value_map.hpp"

namespace fsnav::reactive_base {

struct StairLandmark {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool leads_up = true;
  bool failed = false;  // an attempt to use it did not change the floor
  int to_floor = 0;     // the floor it leads to
  // The heading that walks onto the stair from `position`, a level point next to it: for a
  // passage the robot took, the way it went; for a stair only seen, its fitted axis
  // (stair_axis.hpp). A seen stair whose points give no axis has none: the FSM heads for its points.
  std::optional<double> heading;
  // A stair down only seen: where the robot stood when it saw it (ObjectInstance::seen_from).
  std::optional<Eigen::Vector2d> seen_from;
};

// Why a floor stalled (docs/reactive_base.md, "Floors").
enum class FloorStallCause {
  None,
  NoFrontier,  // nothing left to explore
  NoGain,      // the last window of steps uncovered less than one small room
  NoValue,     // a window of steps on the floor, and no frontier's value above the no-cue level
};

struct FloorState {
  FloorState(int index, const GridTransform& transform, int cells, const ReactiveConfig& config)
      : index(index),
        occupancy(transform, cells, cells, config.map.inflation_radius_m()),
        values(transform, cells, cells),
        stair_rooms(transform, cells, cells),
        searched(transform, cells, cells),
        goals(config.objects),
        stairs_seen(config.objects),
        tracker(config.frontiers.match_radius_m),
        scan_remaining(config.behaviour.scan_turns),
        stair_config_(config.stairs) {}

  int index;
  OccupancyMap occupancy;
  ValueMap values;
  ValueMap stair_rooms;   // per cell, the fused probability that views of it showed frontiers.stair_search_room
  SearchedMap searched;   // per cell, the close views of it without a goal candidate
  ObjectMap goals;        // goal-category instances (gate-accepted or fail-open)
  ObjectMap stairs_seen;  // stair detections, clustered like objects
  std::vector<StairLandmark> passages;  // stairs the robot came by or left by, both ends known
  FrontierTracker tracker;
  std::vector<Frontier> frontiers;
  std::deque<double> explored_history;  // explored m² per step, for the floor-stall test
  int steps_here = 0;     // steps since the robot last arrived on the floor (the stair search's window)
  int stalls_here = 0;    // floor stalls since then
  int scan_remaining;
  int rescans = 0;
  bool exhausted = false;  // no frontier left and nothing recovered it
  // The cause of the floor's last stall. A floor left for lack of a cue still had area coming
  // and is worth coming back to; one that stalled by its gain or its frontiers gave up.
  FloorStallCause last_stall = FloorStallCause::None;

  // Passages first, then the stairs seen whose direction is known (leads_up). A seen stair up
  // whose points fit a ramp is entered at its foot, along its axis (a stair down keeps its
  // approach by seen_from).
  std::vector<StairLandmark> stairs() const;

 private:
  // A seen stair leads up when some of its points rise `stairs.direction_min_height_m` above
  // the floor and none fall as far below it, down the other way; with both, by its centroid.
  // With all its points at the floor's level it has no direction yet, and is no landmark: the
  // first points of a flight up are its foot, and a run taken "down" there failed the stair.
  std::optional<bool> leads_up(size_t instance) const;
  std::optional<StairLandmark> seen_stair(size_t instance) const;
  StairConfig stair_config_;
};

// A floor map centred on (x, y), `size_m` on a side.
inline std::unique_ptr<FloorState> make_floor(int index, double x, double y, const ReactiveConfig& config) {
  const int cells = static_cast<int>(config.map.size_m / config.map.resolution_m);
  const GridTransform transform{x - config.map.size_m / 2, y - config.map.size_m / 2, config.map.resolution_m};
  return std::make_unique<FloorState>(index, transform, cells, config);
}

}  // namespace fsnav::reactive_base
