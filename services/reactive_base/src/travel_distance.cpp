#include "fsnav/reactive_base/travel_distance.hpp"

#include <algorithm>
#include <cmath>

namespace fsnav::reactive_base {

void TravelDistances::classify_blocks(const OccupancyMap& map) {
  state_.assign(static_cast<size_t>(rows_) * cols_, BlockState::Unknown);
  const Grid<CellState>& cells = map.states();
  // Block by block, its rows of cells in turn: no division per cell, and a block is done at its
  // first obstacle.
  for (int br = 0; br < rows_; ++br) {
    const int r0 = window_.row_min + br * block_, r1 = std::min(r0 + block_, window_.row_max + 1);
    for (int bc = 0; bc < cols_; ++bc) {
      const int c0 = window_.col_min + bc * block_, c1 = std::min(c0 + block_, window_.col_max + 1);
      BlockState b = BlockState::Unknown;
      for (int r = r0; r < r1 && b != BlockState::Blocked; ++r) {
        const CellState* row = &cells[Cell{r, 0}];
        for (int c = c0; c < c1; ++c) {
          if (row[c] == CellState::Obstacle) {
            b = BlockState::Blocked;
            break;
          }
          if (row[c] == CellState::Free) b = BlockState::Free;
        }
      }
      state_[static_cast<size_t>(index(br, bc))] = b;
    }
  }
}

void TravelDistances::compute(const OccupancyMap& map, const Cell& from, const CellBounds& window,
                              double unknown_factor, int block) {
  window_ = window;
  block_ = std::max(1, block);
  rows_ = window.empty() ? 0 : (window.row_max - window.row_min) / block_ + 1;
  cols_ = window.empty() ? 0 : (window.col_max - window.col_min) / block_ + 1;
  metres_per_unit_ = map.transform().resolution * block_ / kStraight;
  units_.assign(static_cast<size_t>(rows_) * cols_, kUnreached);
  if (window.empty() || from.row < window.row_min || from.row > window.row_max || from.col < window.col_min ||
      from.col > window.col_max) {
    return;
  }
  classify_blocks(map);
  const uint32_t unknown_straight = static_cast<uint32_t>(std::lround(kStraight * unknown_factor));
  const uint32_t unknown_diagonal = static_cast<uint32_t>(std::lround(kDiagonal * unknown_factor));
  // Dial's algorithm: the costs are small integers, so a ring of max-cost + 1 buckets holds
  // every open distance at once.
  buckets_.resize(std::max(kDiagonal, unknown_diagonal) + 1);
  for (auto& b : buckets_) b.clear();
  const int start = index((from.row - window.row_min) / block_, (from.col - window.col_min) / block_);
  units_[static_cast<size_t>(start)] = 0;
  buckets_[0].push_back(start);
  size_t open = 1;
  for (uint32_t d = 0; open > 0; ++d) {
    std::vector<int>& bucket = buckets_[d % buckets_.size()];
    // A block is expanded only from the bucket of its final distance; later copies are stale.
    while (!bucket.empty()) {
      const int i = bucket.back();
      bucket.pop_back();
      --open;
      if (units_[static_cast<size_t>(i)] != d) continue;
      const int r = i / cols_, c = i % cols_;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int nr = r + dr, nc = c + dc;
          if ((dr == 0 && dc == 0) || nr < 0 || nr >= rows_ || nc < 0 || nc >= cols_) continue;
          const int j = index(nr, nc);
          const BlockState s = state_[static_cast<size_t>(j)];
          if (s == BlockState::Blocked) continue;
          const bool diagonal = dr != 0 && dc != 0;
          const uint32_t step = s == BlockState::Unknown ? (diagonal ? unknown_diagonal : unknown_straight)
                                                         : (diagonal ? kDiagonal : kStraight);
          if (d + step < units_[static_cast<size_t>(j)]) {
            units_[static_cast<size_t>(j)] = d + step;
            buckets_[(d + step) % buckets_.size()].push_back(j);
            ++open;
          }
        }
      }
    }
  }
}

uint32_t TravelDistances::units_at(int block_row, int block_col) const {
  if (block_row < 0 || block_row >= rows_ || block_col < 0 || block_col >= cols_) return kUnreached;
  return units_[static_cast<size_t>(index(block_row, block_col))];
}

std::optional<double> TravelDistances::metres_to(const Cell& cell) const {
  if (window_.empty() || cell.row < window_.row_min || cell.row > window_.row_max || cell.col < window_.col_min ||
      cell.col > window_.col_max) {
    return std::nullopt;
  }
  const int br = (cell.row - window_.row_min) / block_, bc = (cell.col - window_.col_min) / block_;
  if (const uint32_t own = units_at(br, bc); own != kUnreached) return own * metres_per_unit_;
  uint32_t best = kUnreached;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const uint32_t u = units_at(br + dr, bc + dc);
      if (u != kUnreached) best = std::min(best, u + ((dr != 0 && dc != 0) ? kDiagonal : kStraight));
    }
  }
  if (best == kUnreached) return std::nullopt;
  return best * metres_per_unit_;
}

}  // namespace fsnav::reactive_base
