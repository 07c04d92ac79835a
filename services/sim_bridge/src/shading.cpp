#include "shading.hpp"

#include <algorithm>
#include <cmath>

namespace fsnav::sim::shading {

float stair_shade(const building::Building& building, const building::Floor& floor, const building::Stair& stair, double x, double y, double z) {
  const double z0 = building.floor(stair.lower_floor)->elevation_m, z1 = building.floor(stair.upper_floor)->elevation_m;
  const double along_m = std::clamp(stair.along(x, y), 0.0, 1.0) * stair.length();
  const double surface_z = z0 + along_m * (z1 - z0) / stair.length();
  const bool on_surface = std::abs(z + floor.elevation_m - surface_z) < 0.02;
  const bool nosing = std::fmod(along_m, 0.25) < 0.04;
  return (on_surface ? (nosing ? 0.55f : 1.0f) : 0.7f) * texture(along_m, stair.lateral(x, y));
}

void shade_block(const RowSurfaces& row, size_t start, int count, uint8_t* out) {
  constexpr int n = kShadeBlock;
  const double* u = row.u.data() + start;
  const double* v = row.v.data() + start;
  int32_t cu[n], cv[n];
  for (int i = 0; i < n; ++i) {  // texture_cell, written as a select so that it vectorizes
    const double x = u[i] * 50, y = v[i] * 50;
    const int32_t tx = static_cast<int32_t>(x), ty = static_cast<int32_t>(y);
    cu[i] = x < static_cast<double>(tx) ? tx - 1 : tx;
    cv[i] = y < static_cast<double>(ty) ? ty - 1 : ty;
  }
  float light[n], factor[n];
  for (int i = 0; i < n; ++i) light[i] = brightness(hash2(cu[i], cv[i]));  // for every pixel: no branch
  const int32_t* textured = row.textured.data() + start;
  const float* shade = row.shade.data() + start;
  const float* fog = row.fog.data() + start;
  for (int i = 0; i < n; ++i) light[i] = textured[i] ? light[i] : 1.0f;  // a select, apart from the products
  for (int i = 0; i < n; ++i) factor[i] = shade[i] * light[i] * fog[i];
  const building::Rgb* base = row.base.data() + start;
  for (int i = 0; i < count; ++i, out += 3) {  // interleaved bytes: scalar is cheaper here
    out[0] = to_byte(base[i].r * factor[i]);
    out[1] = to_byte(base[i].g * factor[i]);
    out[2] = to_byte(base[i].b * factor[i]);
  }
}

}  // namespace fsnav::sim::shading
