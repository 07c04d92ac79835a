#include "fsnav/reactive_base/travel_distance.hpp"

#include <algorithm>
#include <cmath>

namespace fsnav::reactive_base {

void TravelDistances::compute(const OccupancyMap& map, const Cell& from, const CellBounds& window,
                              double unknown_factor) {
  window_ = window;
  metres_per_unit_ = map.transform().resolution / kStraight;
  const int rows = window.row_max - window.row_min + 1, cols = window.col_max - window.col_min + 1;
  units_.assign(window.empty() ? 0 : static_cast<size_t>(rows) * cols, kUnreached);
  if (window.empty() || from.row < window.row_min || from.row > window.row_max || from.col < window.col_min ||
      from.col > window.col_max) {
    return;
  }
  // Integer move costs: a free cell's straight and diagonal steps, an unknown cell's scaled.
  const uint32_t unknown_straight = static_cast<uint32_t>(std::lround(kStraight * unknown_factor));
  const uint32_t unknown_diagonal = static_cast<uint32_t>(std::lround(kDiagonal * unknown_factor));
  // Dial's algorithm: the costs are small integers, so a ring of max-cost + 1 buckets holds
  // every open distance at once.
  buckets_.resize(std::max(kDiagonal, unknown_diagonal) + 1);
  for (auto& b : buckets_) b.clear();
  auto local = [&](int r, int c) { return (r - window.row_min) * cols + (c - window.col_min); };
  units_[static_cast<size_t>(local(from.row, from.col))] = 0;
  buckets_[0].push_back(local(from.row, from.col));
  size_t open = 1;
  for (uint32_t d = 0; open > 0; ++d) {
    std::vector<int>& bucket = buckets_[d % buckets_.size()];
    // A cell is relaxed only from the bucket of its final distance; later copies are stale.
    while (!bucket.empty()) {
      const int i = bucket.back();
      bucket.pop_back();
      --open;
      if (units_[static_cast<size_t>(i)] != d) continue;
      const int r = window.row_min + i / cols, c = window.col_min + i % cols;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          if (dr == 0 && dc == 0) continue;
          const int nr = r + dr, nc = c + dc;
          if (nr < window.row_min || nr > window.row_max || nc < window.col_min || nc > window.col_max) continue;
          const CellState state = map.state(Cell{nr, nc});
          if (state == CellState::Obstacle) continue;
          const bool diagonal = dr != 0 && dc != 0;
          const uint32_t step = state == CellState::Unknown ? (diagonal ? unknown_diagonal : unknown_straight)
                                                            : (diagonal ? kDiagonal : kStraight);
          const int j = local(nr, nc);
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

std::optional<double> TravelDistances::metres_to(const Cell& cell) const {
  if (window_.empty() || cell.row < window_.row_min || cell.row > window_.row_max || cell.col < window_.col_min ||
      cell.col > window_.col_max) {
    return std::nullopt;
  }
  const int cols = window_.col_max - window_.col_min + 1;
  const uint32_t u = units_[static_cast<size_t>((cell.row - window_.row_min) * cols + (cell.col - window_.col_min))];
  if (u == kUnreached) return std::nullopt;
  return u * metres_per_unit_;
}

}  // namespace fsnav::reactive_base
