#pragma once
// Per-floor occupancy at the map resolution: unknown / free / obstacle, the agent-radius
// inflation band around obstacles, and the explored area.
#include <cstdint>
#include <vector>

#include "fsnav/reactive_base/grid.hpp"
#include "fsnav/reactive_base/view_scan.hpp"

namespace fsnav::reactive_base {

enum class CellState : uint8_t { Unknown = 0, Free = 1, Obstacle = 2 };

class OccupancyMap {
 public:
  OccupancyMap(const GridTransform& transform, int rows, int cols, double agent_radius_m);

  // Obstacle points first, then the free cells of the view (obstacles stay obstacles).
  void integrate(const ViewScan& scan, const std::vector<VisibleCell>& visible);
  // Where the robot stands is free whatever the depth said.
  void mark_footprint(double x, double y, double radius_m);
  void mark_obstacle(const Cell& cell);
  void mark_free(const Cell& cell);

  CellState state(const Cell& c) const { return state_[c]; }
  bool inflated(const Cell& c) const { return inflation_[c] > 0; }
  bool contains(const Cell& c) const { return state_.contains(c); }
  int rows() const { return state_.rows(); }
  int cols() const { return state_.cols(); }
  const GridTransform& transform() const { return transform_; }
  const Grid<CellState>& states() const { return state_; }
  const CellBounds& explored_bounds() const { return bounds_; }
  // The free cells with an unknown 4-neighbour (frontier cells, the inflation band aside),
  // kept up to date cell by cell as states change, so that frontier extraction need not scan
  // the explored area. In no particular order.
  const std::vector<Cell>& frontier_candidates() const { return candidates_; }
  // A cell's index in frontier_candidates(), or -1 when it is none.
  int candidate_index(const Cell& c) const { return candidate_slot_[c] - 1; }
  double explored_m2() const { return explored_cells_ * transform_.resolution * transform_.resolution; }

 private:
  void set_state(const Cell& c, CellState s);
  void stamp_inflation(const Cell& c, int delta);
  bool touches_unknown(const Cell& c) const;
  // Adds `c` to or removes it from the frontier candidates after its or a neighbour's change.
  void update_candidate(const Cell& c);

  GridTransform transform_;
  Grid<CellState> state_;
  Grid<uint16_t> inflation_;  // number of obstacle cells within the agent radius
  std::vector<Cell> inflation_disk_;
  Grid<int32_t> candidate_slot_;  // index in candidates_ + 1; 0 when not a candidate
  std::vector<Cell> candidates_;
  CellBounds bounds_;
  long explored_cells_ = 0;
};

}  // namespace fsnav::reactive_base
