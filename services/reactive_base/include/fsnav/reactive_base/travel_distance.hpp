#pragma once
// Distances from the robot over the floor's map, in metres along 8-connected moves: how far a
// frontier is to walk to, where the straight line ran through walls. A frontier in the next
// room, 2 m off through a wall and 10 m round by the door, ranked as near, and a robot sent
// there passed nearer ones on its way and came back for them (docs/reactive_base.md,
// "Frontiers are ranked by the walk").
#include <cstdint>
#include <optional>
#include <vector>

#include "fsnav/reactive_base/occupancy_map.hpp"

namespace fsnav::reactive_base {

class TravelDistances {
 public:
  // Obstacles block; unknown cells cost `unknown_factor` times a free cell's length, as the
  // planner weighs them (1 + planner.unknown_cost). Only cells within `window` are reached.
  void compute(const OccupancyMap& map, const Cell& from, const CellBounds& window, double unknown_factor);

  // Metres to `cell`, or nullopt when it is outside the window or cannot be reached.
  std::optional<double> metres_to(const Cell& cell) const;

 private:
  // Chamfer steps: 5 per straight move and 7 per diagonal (7/5 = 1.4 for √2, 1 % off), so a
  // bucket queue (Dial) orders the cells without a heap.
  static constexpr uint32_t kStraight = 5, kDiagonal = 7;
  static constexpr uint32_t kUnreached = UINT32_MAX;

  CellBounds window_;
  double metres_per_unit_ = 0;
  std::vector<uint32_t> units_;  // per window cell, row-major
  std::vector<std::vector<int>> buckets_;
};

}  // namespace fsnav::reactive_base
