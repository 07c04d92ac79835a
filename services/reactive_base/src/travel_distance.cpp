#include "fsnav/reactive_base/travel_distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fsnav::reactive_base {

static_assert(sizeof(CellState) == 1 && static_cast<uint8_t>(CellState::Unknown) == 0 &&
                  static_cast<uint8_t>(CellState::Free) == 1 && static_cast<uint8_t>(CellState::Obstacle) == 2,
              "classify_blocks reads the states as the bytes 0, 1 and 2");

void TravelDistances::classify_blocks(const OccupancyMap& map) {
  state_.assign(static_cast<size_t>(rows_) * cols_, BlockState::Unknown);
  const Grid<CellState>& cells = map.states();
  // Block by block, its rows of cells in turn: no division per cell, and a block is done at its
  // first row with an obstacle.
  for (int br = 0; br < rows_; ++br) {
    const int r0 = window_.row_min + br * block_, r1 = std::min(r0 + block_, window_.row_max + 1);
    for (int bc = 0; bc < cols_; ++bc) {
      const int c0 = window_.col_min + bc * block_, c1 = std::min(c0 + block_, window_.col_max + 1);
      // The states are the bytes 0 (unknown), 1 (free) and 2 (obstacle): OR-ing a block's bytes
      // says whether it holds any free cell (bit 0) and any obstacle (bit 1), four cells a load.
      uint32_t seen = 0;
      for (int r = r0; r < r1 && !(seen & 0x02020202u); ++r) {
        const auto* row = reinterpret_cast<const uint8_t*>(&cells[Cell{r, 0}]);
        int c = c0;
        for (; c + 4 <= c1; c += 4) {
          uint32_t four;
          std::memcpy(&four, row + c, sizeof four);
          seen |= four;
        }
        for (; c < c1; ++c) seen |= row[c];
      }
      state_[static_cast<size_t>(index(br, bc))] = (seen & 0x02020202u)   ? BlockState::Blocked
                                                   : (seen & 0x01010101u) ? BlockState::Free
                                                                          : BlockState::Unknown;
    }
  }
}

size_t TravelDistances::mark_targets(const std::vector<Cell>& targets) {
  target_.assign(state_.size(), 0);
  size_t marked = 0;
  for (const Cell& t : targets) {
    if (!in_window(t)) continue;
    const auto [br, bc] = block_of(t);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = br + dr, c = bc + dc;
        if (r < 0 || r >= rows_ || c < 0 || c >= cols_) continue;
        const size_t i = static_cast<size_t>(index(r, c));
        if (target_[i] || state_[i] == BlockState::Blocked) continue;
        target_[i] = 1;
        ++marked;
      }
    }
  }
  return marked;
}

void TravelDistances::compute(const OccupancyMap& map, const Cell& from, const CellBounds& window,
                              double unknown_factor, int block, const std::vector<Cell>& targets) {
  window_ = window;
  block_ = std::max(1, block);
  rows_ = window.empty() ? 0 : (window.row_max - window.row_min) / block_ + 1;
  cols_ = window.empty() ? 0 : (window.col_max - window.col_min) / block_ + 1;
  metres_per_unit_ = map.transform().resolution * block_ / kStraight;
  units_.assign(static_cast<size_t>(rows_) * cols_, kUnreached);
  horizon_ = kUnreached;
  if (!in_window(from)) return;
  classify_blocks(map);
  size_t unsettled_targets = mark_targets(targets);
  if (unsettled_targets == 0) return;  // nothing to measure: every block stays unreached
  const uint32_t unknown_straight = static_cast<uint32_t>(std::lround(kStraight * unknown_factor));
  const uint32_t unknown_diagonal = static_cast<uint32_t>(std::lround(kDiagonal * unknown_factor));
  // Dial's algorithm: the costs are small integers, so a ring of more than max-cost buckets
  // holds every open distance at once; a power of two, so that the ring index is a mask.
  size_t ring = 1;
  while (ring <= std::max(kDiagonal, unknown_diagonal)) ring *= 2;
  buckets_.resize(ring);
  const size_t mask = ring - 1;
  for (auto& b : buckets_) b.clear();
  const auto [start_row, start_col] = block_of(from);
  const int start = index(start_row, start_col);
  units_[static_cast<size_t>(start)] = 0;
  buckets_[0].push_back(start);
  size_t open = 1;
  for (uint32_t d = 0; open > 0; ++d) {
    std::vector<int>& bucket = buckets_[d & mask];
    // A block is expanded only from the bucket of its final distance; later copies are stale.
    while (!bucket.empty()) {
      const int i = bucket.back();
      bucket.pop_back();
      --open;
      if (units_[static_cast<size_t>(i)] != d) continue;
      // Settled: its distance is final. Once the last target block is, the rest cannot change them.
      if (target_[static_cast<size_t>(i)]) {
        target_[static_cast<size_t>(i)] = 0;
        if (--unsettled_targets == 0) {
          horizon_ = d;  // a block still open at d is final too: nothing left can lower it
          return;
        }
      }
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
            buckets_[(d + step) & mask].push_back(j);
            ++open;
          }
        }
      }
    }
  }
}

uint32_t TravelDistances::units_at(int block_row, int block_col) const {
  if (block_row < 0 || block_row >= rows_ || block_col < 0 || block_col >= cols_) return kUnreached;
  const uint32_t u = units_[static_cast<size_t>(index(block_row, block_col))];
  return u <= horizon_ ? u : kUnreached;
}

std::optional<double> TravelDistances::metres_to(const Cell& cell) const {
  if (!in_window(cell)) return std::nullopt;
  const auto [br, bc] = block_of(cell);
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
