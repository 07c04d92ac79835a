#include "shading.hpp"

#include <algorithm>
#include <cmath>

namespace fsnav::sim_bridge::shading {

namespace {
// 0 for a missing floor: the renderer casts no ramp for such a stair, so it is never shaded.
double elevation_of(const building::Building& building, int floor) {
  const building::Floor* f = building.floor(floor);
  return f ? f->elevation_m : 0.0;
}
}  // namespace

StairShading::StairShading(const building::Building& building, const building::Stair& stair)
    : bottom_x(stair.bottom_x),
      bottom_y(stair.bottom_y),
      axis_x(stair.top_x - stair.bottom_x),
      axis_y(stair.top_y - stair.bottom_y),
      length(stair.length()),
      length_sq(length * length),
      z0(elevation_of(building, stair.lower_floor)),
      z1(elevation_of(building, stair.upper_floor)) {}

float StairShading::shade(double floor_elevation_m, double x, double y, double z) const {
  const double rx = x - bottom_x, ry = y - bottom_y;
  const double along = (rx * axis_x + ry * axis_y) / length_sq;  // Stair::along
  const double lateral = (-rx * axis_y + ry * axis_x) / length;  // Stair::lateral
  const double along_m = std::clamp(along, 0.0, 1.0) * length;
  const double surface_z = z0 + along_m * (z1 - z0) / length;
  const bool on_surface = std::abs(z + floor_elevation_m - surface_z) < 0.02;
  const bool nosing = remainder_below(along_m, 0.25, 0.04);  // along_m ≥ 0: std::fmod's outcome
  return (on_surface ? (nosing ? 0.55f : 1.0f) : 0.7f) * texture(along_m, lateral);
}

FSNAV_SHADE_BLOCK_CLONES void shade_block(const RowSurfaces& row, size_t start, int count, uint8_t* out) {
  constexpr int n = kShadeBlock;
  const double* u = row.u.data() + start;
  const double* v = row.v.data() + start;
  int32_t cu[n], cv[n];
  for (int i = 0; i < n; ++i) cu[i] = floor_to_int_select(u[i] * 50), cv[i] = floor_to_int_select(v[i] * 50);
  float light[n], factor[n];
  for (int i = 0; i < n; ++i) light[i] = brightness(hash2(cu[i], cv[i]));  // for every pixel: no branch
  const int32_t* textured = row.textured.data() + start;
  const float* shade = row.shade.data() + start;
  const float* fog = row.fog.data() + start;
  for (int i = 0; i < n; ++i) light[i] = textured[i] ? light[i] : 1.0f;  // a select, apart from the products
  for (int i = 0; i < n; ++i) factor[i] = shade[i] * light[i] * fog[i];
  uint32_t rgb[n];
  rgb_words(row.red.data() + start, row.green.data() + start, row.blue.data() + start, factor, rgb);
  store_rgb_words(rgb, count, out);
}

}  // namespace fsnav::sim_bridge::shading
