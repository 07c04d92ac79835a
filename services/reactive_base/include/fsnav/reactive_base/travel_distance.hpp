#pragma once
// Distances from the robot over the floor's map, in metres along 8-connected moves: how far a
// frontier is to walk to, where the straight line ran through walls. A frontier in the next
// room, 2 m off through a wall and 10 m round by the door, ranked as near, and a robot sent
// there passed nearer ones on its way and came back for them (docs/reactive_base.md,
// "Frontiers are ranked by the walk").
//
// The walk is measured on blocks of `block` × `block` map cells (20 cm at 5 cm cells): at the
// map's own cells it cost 4.4 ms a step on bench_reactive's floor, at blocks of 4 a sixteenth of
// the cells. A block with an obstacle cell blocks, so a wall one cell thick still does; a block
// with free cells and no obstacle is free; the rest is unknown.
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "fsnav/reactive_base/occupancy_map.hpp"

namespace fsnav::reactive_base {

class TravelDistances {
 public:
  // Obstacles block; unknown blocks cost `unknown_factor` times a free block's length, as the
  // planner weighs unknown cells (1 + planner.unknown_cost). Only blocks within `window` are
  // reached. The robot's own block is the start whatever it holds. The search ends once every
  // block that metres_to() reads for the `targets` is settled: what it says of them is what the
  // whole field would say, and the blocks beyond the farthest target are not walked (docs/
  // performance.md, "Session 20").
  void compute(const OccupancyMap& map, const Cell& from, const CellBounds& window, double unknown_factor, int block,
               const std::vector<Cell>& targets);

  // Metres to `cell`. A cell whose block blocks (a frontier beside a wall shares its block with
  // the wall) is reached through its nearest reached neighbour block. Nullopt when neither its
  // block nor a neighbour was reached, or it lies outside the window; and for a cell farther than
  // the last target, which the search did not walk to.
  std::optional<double> metres_to(const Cell& cell) const;

 private:
  enum class BlockState : uint8_t { Unknown, Free, Blocked };
  // Chamfer steps: 5 per straight move and 7 per diagonal (7/5 = 1.4 for √2, 1 % off), so a
  // bucket queue (Dial) orders the blocks without a heap.
  static constexpr uint32_t kStraight = 5, kDiagonal = 7;
  static constexpr uint32_t kUnreached = UINT32_MAX;

  void classify_blocks(const OccupancyMap& map);
  // Marks the blocks metres_to() reads for each target (its own, and its neighbours for when its
  // own blocks); returns how many of them the search has to settle (the blocked ones it never does).
  size_t mark_targets(const std::vector<Cell>& targets);
  int index(int block_row, int block_col) const { return block_row * cols_ + block_col; }
  // The block (row, column) of a cell in the window.
  std::pair<int, int> block_of(const Cell& c) const {
    return {(c.row - window_.row_min) / block_, (c.col - window_.col_min) / block_};
  }
  bool in_window(const Cell& c) const {
    return !window_.empty() && c.row >= window_.row_min && c.row <= window_.row_max && c.col >= window_.col_min &&
           c.col <= window_.col_max;
  }
  // A block's distance when it is final (settled before the search ended), else kUnreached.
  uint32_t units_at(int block_row, int block_col) const;

  CellBounds window_;
  int block_ = 1, rows_ = 0, cols_ = 0;  // the window in blocks
  double metres_per_unit_ = 0;
  std::vector<BlockState> state_;
  std::vector<uint32_t> units_;
  std::vector<uint8_t> target_;  // per block: 1 while a target block is not settled yet
  uint32_t horizon_ = kUnreached;  // distances up to this are final: the bucket the search ended in
  std::vector<std::vector<int>> buckets_;
};

}  // namespace fsnav::reactive_base
