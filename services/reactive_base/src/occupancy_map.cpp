#include "fsnav/reactive_base/occupancy_map.hpp"

#include <cmath>

namespace fsnav::reactive_base {

OccupancyMap::OccupancyMap(const GridTransform& transform, int rows, int cols, double agent_radius_m)
    : transform_(transform),
      state_(rows, cols, CellState::Unknown),
      inflation_(rows, cols, 0),
      candidate_slot_(rows, cols, 0) {
  const double radius_cells = agent_radius_m / transform.resolution;
  const int reach = static_cast<int>(std::ceil(radius_cells));
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      if (std::hypot(dr, dc) <= radius_cells) inflation_disk_.push_back(Cell{dr, dc});
    }
  }
}

void OccupancyMap::stamp_inflation(const Cell& c, int delta) {
  for (const Cell& d : inflation_disk_) {
    const Cell n{c.row + d.row, c.col + d.col};
    if (inflation_.contains(n)) inflation_[n] = static_cast<uint16_t>(inflation_[n] + delta);
  }
}

void OccupancyMap::set_state(const Cell& c, CellState s) {
  CellState& current = state_[c];
  if (current == s) return;
  if (current == CellState::Unknown) {
    ++explored_cells_;
    bounds_.include(c);
  }
  if (current == CellState::Obstacle) stamp_inflation(c, -1);
  if (s == CellState::Obstacle) stamp_inflation(c, +1);
  current = s;
  // A candidate depends on its own state and on its 4-neighbours' being unknown.
  update_candidate(c);
  for (const Cell& n : {Cell{c.row - 1, c.col}, Cell{c.row + 1, c.col}, Cell{c.row, c.col - 1}, Cell{c.row, c.col + 1}})
    if (state_.contains(n)) update_candidate(n);
}

bool OccupancyMap::touches_unknown(const Cell& c) const {
  for (const Cell& n : {Cell{c.row - 1, c.col}, Cell{c.row + 1, c.col}, Cell{c.row, c.col - 1}, Cell{c.row, c.col + 1}})
    if (state_.contains(n) && state_[n] == CellState::Unknown) return true;
  return false;
}

void OccupancyMap::update_candidate(const Cell& c) {
  int32_t& slot = candidate_slot_[c];
  const bool candidate = state_[c] == CellState::Free && touches_unknown(c);
  if (candidate == (slot > 0)) return;
  if (candidate) {
    candidates_.push_back(c);
    slot = static_cast<int32_t>(candidates_.size());
    return;
  }
  // Swap-remove: the last candidate takes this one's place.
  const Cell last = candidates_.back();
  candidates_[static_cast<size_t>(slot - 1)] = last;
  candidate_slot_[last] = slot;
  candidates_.pop_back();
  slot = 0;
}

void OccupancyMap::mark_obstacle(const Cell& cell) {
  if (state_.contains(cell)) set_state(cell, CellState::Obstacle);
}

void OccupancyMap::mark_free(const Cell& cell) {
  if (state_.contains(cell)) set_state(cell, CellState::Free);
}

void OccupancyMap::integrate(const ViewScan& scan, const std::vector<VisibleCell>& visible) {
  for (const Eigen::Vector2d& p : scan.obstacle_xy) {
    // Most points fall on a cell already marked, where set_state would change nothing.
    const Cell c = transform_.world_to_cell(p.x(), p.y());
    if (state_.contains(c) && state_[c] != CellState::Obstacle) set_state(c, CellState::Obstacle);
  }
  for (const VisibleCell& v : visible) {
    if (v.free && state_[v.cell] == CellState::Unknown) set_state(v.cell, CellState::Free);
  }
}

void OccupancyMap::mark_footprint(double x, double y, double radius_m) {
  const Cell centre = transform_.world_to_cell(x, y);
  const int reach = static_cast<int>(std::ceil(radius_m / transform_.resolution));
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const Cell c{centre.row + dr, centre.col + dc};
      if (!state_.contains(c)) continue;
      const Eigen::Vector2d p = transform_.cell_center(c);
      if (std::hypot(p.x() - x, p.y() - y) <= radius_m) set_state(c, CellState::Free);
    }
  }
}

}  // namespace fsnav::reactive_base
