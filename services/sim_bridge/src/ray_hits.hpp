#pragma once
// What one horizontal ray of the renderer meets (its 2-D march's walls, boxes and ramps) and
// what one pixel's ray, the horizontal ray at a given slope, meets first. Shared by the
// renderer's passes (renderer.cpp, column_segments.cpp); private to the sim.
#include <cstdint>
#include <vector>

#include "fsnav/building/categories.hpp"
#include "fsnav/common/geometry.hpp"
#include "fsnav/sim_bridge/renderer.hpp"

namespace fsnav::sim_bridge::raycast {

enum class Face : uint8_t { X, Y, Top, Bottom };

struct Span {
  float s_in, s_out;  // horizontal distances along the ray
  float z0, z1;       // relative to the floor
  int32_t object;     // kPixelWall for the terminating wall
  Face face;
  float u;  // texture coordinate along the face where the ray enters
};

// A stair ramp crossed by a ray: ground height h(s) = a + b·s over [s_in, s_out], relative
// to the rendered floor (≥ 0 on the ramp's lower floor, ≤ 0 on its upper floor).
struct RampSpan {
  float s_in, s_out;
  float a, b;
  int32_t what;  // kPixelStairs - stair index
};

struct RayHits {
  std::vector<Span> spans;  // objects, then at most one wall (last)
  std::vector<RampSpan> ramps;
  Cell last_free{-1, -1};
  double dx = 1, dy = 0;  // horizontal direction
  building::Rgb wall{0, 0, 0};      // colour of the wall the ray ends at
};

// Where the pixel ray z(s) = eye + m·s first meets a ramp's solid (wedge above the floor, or
// the ground around and under an opening), or −1.
inline float hit_ramp(const RampSpan& r, float eye, float m) {
  const float z_in = eye + m * r.s_in;
  if (z_in < r.a + r.b * r.s_in) return r.s_in;  // the face where the ray enters
  if (m < r.b) {
    const float s = (r.a - eye) / (m - r.b);  // down onto the sloped surface
    if (s <= r.s_out) return s;
  }
  if (eye + m * r.s_out < 0) return r.s_out;  // under the floor at the far edge of an opening
  return -1;
}

// A descending ramp on the rendered floor: the opening it goes down through.
inline bool is_opening(const RampSpan& r) { return r.a + r.b * r.s_in <= 1e-4f && r.a + r.b * r.s_out <= 1e-4f; }

// The floor plane is missing over an opening.
inline bool over_opening(const RayHits& ray, float s) {
  for (const RampSpan& r : ray.ramps)
    if (is_opening(r) && s >= r.s_in && s <= r.s_out) return true;
  return false;
}

// What a pixel's ray meets first: the horizontal distance, what it is, and for walls and
// objects the span and the face.
struct PixelHit {
  float s = 1e30f;
  int32_t what = kPixelNothing;
  const Span* span = nullptr;
  Face face = Face::X;
};

// The floor or the ceiling, when the pixel's ray meets it before `hit`.
inline void floor_or_ceiling(const RayHits& ray, float eye, float m, float wall_h, PixelHit& hit) {
  if (m < 0) {
    const float sf = eye / -m;
    if (sf > 0 && sf < hit.s && (ray.ramps.empty() || !over_opening(ray, sf))) hit.s = sf, hit.what = kPixelFloor;
  } else if (m > 0) {
    const float sc = (wall_h - eye) / m;
    if (sc < hit.s) hit.s = sc, hit.what = kPixelCeiling;
  }
}

// What the pixel's ray of slope m (rise per horizontal metre) along `ray` meets first.
// Always inlined: called per pixel from two places, GCC would otherwise make it a call.
[[gnu::always_inline]] inline PixelHit first_hit(const RayHits& ray, float eye, float m, float wall_h) {
  PixelHit hit;
  for (const Span& sp : ray.spans) {
    if (sp.s_in >= hit.s) continue;
    const float z_in = eye + m * sp.s_in;
    float s_hit = -1;
    Face f = sp.face;
    if (z_in >= sp.z0 && z_in <= sp.z1) {
      s_hit = sp.s_in;
    } else if (sp.object != kPixelWall) {
      if (z_in > sp.z1 && m < 0) {
        const float st = (sp.z1 - eye) / m;
        if (st <= sp.s_out) s_hit = st, f = Face::Top;
      } else if (z_in < sp.z0 && m > 0) {
        const float sb = (sp.z0 - eye) / m;
        if (sb <= sp.s_out) s_hit = sb, f = Face::Bottom;
      }
    }
    if (s_hit >= 0 && s_hit < hit.s) hit.s = s_hit, hit.span = &sp, hit.face = f;
  }
  if (hit.span) hit.what = hit.span->object;
  for (const RampSpan& r : ray.ramps) {
    const float s_hit = hit_ramp(r, eye, m);
    if (s_hit >= 0 && s_hit < hit.s) hit.s = s_hit, hit.what = r.what;
  }
  // A wall below the floor can only be seen down through an opening: it is the stairwell, and
  // a detector sees the stairwell as the stair (a level camera's rays are shallower than a
  // 45° ramp, so from above they pass over the treads to the stairwell's walls).
  if (!ray.ramps.empty() && hit.what == kPixelWall && eye + m * hit.s < 0) {  // most rays cross no ramp
    for (const RampSpan& r : ray.ramps)
      if (is_opening(r) && r.s_in <= hit.s) hit.what = r.what, hit.span = nullptr;
  }
  floor_or_ceiling(ray, eye, m, wall_h, hit);
  return hit;
}

}  // namespace fsnav::sim_bridge::raycast
