#pragma once
// Where the robot has looked closely and found no goal: per cell, the frames that showed it
// free within the detector's reliable range (objects.evidence_range_m) while holding no goal
// candidate. The value map says what a view looks like (a living room reads high for "sofa"
// whether or not one is in it); a room walked through without a detection has been searched,
// and its frontiers' cue is spent (docs/reactive_base.md, "Searched rooms").
#include <cstdint>
#include <vector>

#include "fsnav/reactive_base/grid.hpp"
#include "fsnav/reactive_base/value_map.hpp"
#include "fsnav/reactive_base/view_scan.hpp"

namespace fsnav::reactive_base {

class SearchedMap {
 public:
  SearchedMap(const GridTransform& transform, int rows, int cols);

  // One frame without a goal candidate: its free cells within `range_m` count one more view.
  void integrate(const std::vector<VisibleCell>& visible, double range_m);
  int views(const Cell& c) const { return counts_[c]; }
  const GridTransform& transform() const { return transform_; }

 private:
  GridTransform transform_;
  Grid<uint8_t> counts_;  // saturating
};

// How searched the seen cells within `radius_m` of (x, y) are: the mean over the cells the
// value map has seen of min(1, views / `views_to_search`); 0 when none was seen.
double searched_fraction(const SearchedMap& searched, const ValueMap& seen, double x, double y, double radius_m,
                         int views_to_search);

}  // namespace fsnav::reactive_base
