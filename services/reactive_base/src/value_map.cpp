#include "fsnav/reactive_base/value_map.hpp"

#include <cmath>

namespace fsnav::reactive_base {

double cone_confidence(double bearing_rad, double hfov_rad) {
  const double c = std::cos(bearing_rad * (M_PI / 2) / (hfov_rad / 2));
  return 0.25 + 0.75 * c * c;
}

FusedValue fuse_value(FusedValue stored, float new_value, float new_confidence) {
  const float total = stored.confidence + new_confidence;
  if (total <= 0) return stored;
  return FusedValue{(stored.confidence * stored.value + new_confidence * new_value) / total,
                    (stored.confidence * stored.confidence + new_confidence * new_confidence) / total};
}

ValueMap::ValueMap(const GridTransform& transform, int rows, int cols)
    : transform_(transform), cells_(rows, cols, FusedValue{}) {}

void ValueMap::integrate(const std::vector<VisibleCell>& visible, double hfov_rad, float score) {
  for (const VisibleCell& v : visible) {
    FusedValue& cell = cells_[v.cell];
    cell = fuse_value(cell, score, static_cast<float>(cone_confidence(v.bearing_rad, hfov_rad)));
  }
}

double ValueMap::mean_around(double x, double y, double radius_m) const {
  double sum = 0;
  int count = 0;
  for_each_seen_within(x, y, radius_m, [&](const Cell&, const FusedValue& v) {
    sum += v.value;
    ++count;
  });
  return count ? sum / count : 0.0;
}

}  // namespace fsnav::reactive_base
