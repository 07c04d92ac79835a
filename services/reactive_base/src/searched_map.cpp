#include "fsnav/reactive_base/searched_map.hpp"

#include <algorithm>
#include <limits>

namespace fsnav::reactive_base {

SearchedMap::SearchedMap(const GridTransform& transform, int rows, int cols)
    : transform_(transform), counts_(rows, cols, uint8_t{0}) {}

void SearchedMap::integrate(const std::vector<VisibleCell>& visible, double range_m) {
  for (const VisibleCell& v : visible) {
    if (!v.free || v.range_m > range_m) continue;
    uint8_t& count = counts_[v.cell];
    if (count < std::numeric_limits<uint8_t>::max()) ++count;
  }
}

double searched_fraction(const SearchedMap& searched, const ValueMap& seen, double x, double y, double radius_m,
                         int views_to_search) {
  if (views_to_search <= 0) return 0.0;
  double sum = 0;
  int count = 0;
  seen.for_each_seen_within(x, y, radius_m, [&](const Cell& c, const FusedValue&) {
    sum += std::min(1.0, static_cast<double>(searched.views(c)) / views_to_search);
    ++count;
  });
  return count ? sum / count : 0.0;
}

}  // namespace fsnav::reactive_base
