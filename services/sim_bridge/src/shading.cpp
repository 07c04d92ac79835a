#include "shading.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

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

// On x86-64 also built for AVX2 and AVX-512F (the best the CPU has is chosen at load time):
// two and four times the lanes, and the hash's 32-bit products in one instruction each. The
// same IEEE operations lane by lane (neither target brings fused multiply-add, and the
// block's arithmetic has no product followed by a sum to fuse), so the same bytes;
// test_renderer_identity runs whichever clone its machine picks. These names are no targets
// elsewhere (aarch64: a compile error).
#if defined(__x86_64__)
#define FSNAV_SHADE_BLOCK_CLONES [[gnu::target_clones("avx512f", "avx2", "default")]]
#else
#define FSNAV_SHADE_BLOCK_CLONES
#endif
FSNAV_SHADE_BLOCK_CLONES void shade_block(const RowSurfaces& row, size_t start, int count, uint8_t* out) {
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
  // Each pixel's three bytes in the low bytes of a word (vector lanes too), then one 4-byte
  // store per pixel: its fourth byte, 0, is overwritten by the next pixel's store, and the
  // block's last pixel stores only its three.
  static_assert(std::endian::native == std::endian::little, "the word's low byte is the first in memory");
  const uint8_t* red = row.red.data() + start;
  const uint8_t* green = row.green.data() + start;
  const uint8_t* blue = row.blue.data() + start;
  uint32_t rgb[n];
  for (int i = 0; i < n; ++i)
    rgb[i] = uint32_t{to_byte(red[i] * factor[i])} | uint32_t{to_byte(green[i] * factor[i])} << 8 |
             uint32_t{to_byte(blue[i] * factor[i])} << 16;
  for (int i = 0; i + 1 < count; ++i) std::memcpy(out + 3 * i, &rgb[i], 4);
  std::memcpy(out + 3 * (count - 1), &rgb[count - 1], 3);
}

}  // namespace fsnav::sim_bridge::shading
