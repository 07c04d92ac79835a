#pragma once
// Whether a cell offset lies within a radius (in cells), decided as std::hypot(dr, dc) <= radius
// decides it but mostly without the hypot: dr² + dc² is exact, and a relative margin of 1e-9
// on the squared radius dwarfs hypot's rounding (an ulp or so), so where the squares are surely
// below or above, hypot falls on the same side. Near the radius (and for a negative or NaN
// radius) the hypot decides.
#include <cmath>

namespace fsnav::reactive_base {

inline bool offset_within(int dr, int dc, double radius) {
  const double squared = static_cast<double>(dr) * dr + static_cast<double>(dc) * dc;
  if (radius >= 0 && squared < radius * radius * (1 - 1e-9)) return true;
  if (radius >= 0 && squared > radius * radius * (1 + 1e-9)) return false;
  return std::hypot(dr, dc) <= radius;
}

}  // namespace fsnav::reactive_base
