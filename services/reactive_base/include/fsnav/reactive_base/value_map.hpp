#pragma once
// VLFM's value map: per cell an image-text value and a confidence, fused view by view with
// the cone confidence c = 0.25 + 0.75·cos²(θ·(π/2)/(HFOV/2)) (θ from the optical axis):
//   v ← (c_o·v_o + c_n·v_n)/(c_o + c_n),  c ← (c_o² + c_n²)/(c_o + c_n).
#include <cmath>
#include <vector>

#include "fsnav/reactive_base/cell_offset.hpp"
#include "fsnav/reactive_base/grid.hpp"
#include "fsnav/reactive_base/view_scan.hpp"

namespace fsnav::reactive_base {

double cone_confidence(double bearing_rad, double hfov_rad);

struct FusedValue {
  float value = 0;
  float confidence = 0;
};
FusedValue fuse_value(FusedValue stored, float new_value, float new_confidence);

class ValueMap {
 public:
  ValueMap(const GridTransform& transform, int rows, int cols);

  void integrate(const std::vector<VisibleCell>& visible, double hfov_rad, float score);
  FusedValue at(const Cell& c) const { return cells_[c]; }
  // Mean value of the seen cells within `radius_m` of (x, y); 0 when none was seen.
  double mean_around(double x, double y, double radius_m) const;
  // Calls visit(cell, fused) for each seen cell (confidence > 0) within `radius_m` of (x, y).
  template <class Visit>
  void for_each_seen_within(double x, double y, double radius_m, Visit&& visit) const {
    const Cell centre = transform_.world_to_cell(x, y);
    const int reach = static_cast<int>(std::ceil(radius_m / transform_.resolution));
    for (int dr = -reach; dr <= reach; ++dr) {
      for (int dc = -reach; dc <= reach; ++dc) {
        const Cell c{centre.row + dr, centre.col + dc};
        if (!cells_.contains(c) || cells_[c].confidence <= 0 || !offset_within(dr, dc, reach)) continue;
        visit(c, cells_[c]);
      }
    }
  }
  const GridTransform& transform() const { return transform_; }
  const Grid<FusedValue>& cells() const { return cells_; }

 private:
  GridTransform transform_;
  Grid<FusedValue> cells_;
};

}  // namespace fsnav::reactive_base
