#pragma once
// Frontiers: connected runs of explored free cells that touch unknown space (8-connected
// runs, kept cell by cell as the map changes), at least a minimum size, each with a waypoint at the arc-length
// midpoint of the run. A tracker keeps ids and discovery keyframes across steps.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/occupancy_map.hpp"

namespace fsnav::reactive_base {

struct Frontier {
  uint32_t id = 0;
  Cell waypoint_cell;
  Eigen::Vector2d waypoint = Eigen::Vector2d::Zero();
  int size_cells = 0;
  double value = 0;
  double distance_m = 0;  // straight-line from the robot
  // While the floor is in the stair search, the probability that views of the frontier showed
  // the room stairs open onto (frontiers.stair_search_room); else 0.
  double stair_room = 0;
  uint32_t discovery_keyframe_id = 0;
};

// Which free cells may be frontier cells. Cells of the inflation band (within the agent radius
// of an obstacle) are normally left out: the robot's centre should not stand there, and gaps
// in a projected wall would show up as frontiers. A doorway seen from inside a room at a
// grazing angle, though, is only a sliver of free cells next to its jambs, all in the band;
// a floor whose only exit is such a sliver has no frontier without them.
enum class FrontierCells { OutsideInflation, IncludingInflation };

std::vector<Frontier> extract_frontiers(const OccupancyMap& map, int min_size_cells,
                                        FrontierCells cells = FrontierCells::OutsideInflation);

// What a frontier is worth to the reactive base: its value less `distance_weight_per_m` for
// each metre to it. A value below `cue_min_value` counts as that level: below it a value is the
// image-text score's noise about a view without a cue, and frontiers without a cue rank by
// their distance alone. With weight 0 and no cue level it is VLFM's argmax of value. In the
// stair search a frontier counts as `stair_search_nearer_m` x its stair_room metres nearer.
double frontier_utility(const Frontier& frontier, const FrontierConfig& config);

// The reactive base's own choice: the highest utility; among equal utilities, the nearer
// one. end() when there is none.
std::vector<Frontier>::const_iterator best_frontier(const std::vector<Frontier>& frontiers, const FrontierConfig& config);

class FrontierTracker {
 public:
  explicit FrontierTracker(double match_radius_m) : match_radius_m_(match_radius_m) {}
  // Gives each frontier the id and discovery keyframe of the previous frontier it matches,
  // or a new id discovered at `keyframe_id`.
  void track(std::vector<Frontier>& frontiers, uint32_t keyframe_id);

 private:
  double match_radius_m_;
  std::vector<Frontier> previous_;
  uint32_t next_id_ = 1;
};

}  // namespace fsnav::reactive_base
