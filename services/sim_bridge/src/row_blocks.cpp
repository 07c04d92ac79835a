#include "row_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "fsnav/sim_bridge/renderer.hpp"

namespace fsnav::sim_bridge::shading {

namespace {
size_t padded(int width) { return static_cast<size_t>((width + kShadeBlock - 1) / kShadeBlock * kShadeBlock); }
}  // namespace

void BlockKinds::resize(int width) {
  kind_.assign(padded(width), Other);
  count_.assign(kind_.size() / kShadeBlock * 3, 0);
  for (size_t b = 0; b < kind_.size() / kShadeBlock; ++b) count_[b * 3 + Other] = kShadeBlock;
}

void BlockKinds::set(int column, Kind kind) {
  Kind& k = kind_[static_cast<size_t>(column)];
  int32_t* count = &count_[static_cast<size_t>(column / kShadeBlock) * 3];
  --count[k], ++count[kind], k = kind;
}

void FaceColumns::resize(int width) {
  const size_t n = padded(width);
  for (auto* f : {&s, &face_shade, &skirting_below, &fog, &depth_m, &red, &green, &blue}) f->assign(n, 0.0f);
  v_scale.assign(n, 0.0);
  cell_u.assign(n, 0);
  depth_mm.assign(n, 0);
  instance.assign(n, 0);
}

void FaceColumns::set(int i, const Face& face) {
  const size_t k = static_cast<size_t>(i);
  s[k] = face.s, face_shade[k] = face.face_shade, skirting_below[k] = face.skirting_below, v_scale[k] = face.v_scale;
  cell_u[k] = texture_cell(face.u);
  fog[k] = face.fog, depth_m[k] = face.depth_m, depth_mm[k] = face.depth_mm, instance[k] = face.instance;
  red[k] = face.colour.r, green[k] = face.colour.g, blue[k] = face.colour.b;
}

// As the pixel pass and shade_block for these pixels: pz = eye + m·s; v = pz·v_scale (the
// pass's (double)pz for walls, pz·2.0 for boxes: ×1.0 is exact); the shade, face × skirting
// (a box's ×1.0 is exact); textured; factor = shade · light · fog.
FSNAV_SHADE_BLOCK_CLONES void shade_face_block(const FaceColumns& columns, size_t first_column, const float* slope, float eye,
                                               uint8_t* rgb, float* depth_m, uint16_t* depth_mm, int32_t* instance) {
  constexpr int n = kShadeBlock;
  const size_t c = first_column;
  const float* s = columns.s.data() + c;
  const float* face_shade = columns.face_shade.data() + c;
  const float* skirting_below = columns.skirting_below.data() + c;
  const double* v_scale = columns.v_scale.data() + c;
  const int32_t* cell_u = columns.cell_u.data() + c;
  const float* fog = columns.fog.data() + c;
  float pz[n], factor[n];
  int32_t cell_v[n];
  for (int i = 0; i < n; ++i) pz[i] = eye + slope[i] * s[i];
  for (int i = 0; i < n; ++i) cell_v[i] = floor_to_int_select(static_cast<double>(pz[i]) * v_scale[i] * 50);
  float skirting[n], light[n];
  for (int i = 0; i < n; ++i) skirting[i] = pz[i] < skirting_below[i] ? 0.55f : 1.0f;
  for (int i = 0; i < n; ++i) light[i] = brightness(hash2(cell_u[i], cell_v[i]));
  for (int i = 0; i < n; ++i) factor[i] = face_shade[i] * skirting[i] * light[i] * fog[i];
  uint32_t words[n];
  rgb_words(columns.red.data() + c, columns.green.data() + c, columns.blue.data() + c, factor, words);
  store_rgb_words(words, n, rgb);
  face_block_depths(columns, first_column, depth_m, depth_mm, instance);
}

void face_block_depths(const FaceColumns& columns, size_t first_column, float* depth_m, uint16_t* depth_mm, int32_t* instance) {
  constexpr int n = kShadeBlock;
  const size_t c = first_column;
  std::memcpy(depth_m, columns.depth_m.data() + c, n * sizeof(float));
  std::memcpy(depth_mm, columns.depth_mm.data() + c, n * sizeof(uint16_t));
  std::memcpy(instance, columns.instance.data() + c, n * sizeof(int32_t));
}

void PlaneColumns::resize(int width) {
  const size_t n = padded(width);
  floor.assign(n, 0);
  dx.assign(n, 0.0);
  dy.assign(n, 0.0);
}

void PlaneColumns::set(int i, bool is_floor, double ray_dx, double ray_dy) {
  const size_t k = static_cast<size_t>(i);
  floor[k] = is_floor ? 1 : 0, dx[k] = ray_dx, dy[k] = ray_dy;
}

namespace {
// The plank seams of a block's floor hits: remainder_below(|py| + 1000, 0.2, 0.01) as
// selects, 1 or 0 where its first two tests decide, 2 where it would call fmod or the
// quotient exceeds int32 (where the truncation here would differ from its int64 one): those
// ask remainder_below itself (shade_plane_block).
[[gnu::always_inline]] inline void plank_seams(const double* py, int32_t* seam) {
  constexpr int n = kShadeBlock;
  double x[n], q[n], r[n], margin[n];
  int32_t small[n], above_0[n], below_threshold[n], above_threshold[n], below_period[n];
  for (int i = 0; i < n; ++i) x[i] = std::abs(py[i]) + 1000.0;
  for (int i = 0; i < n; ++i) q[i] = x[i] / 0.2;
  for (int i = 0; i < n; ++i) small[i] = q[i] < 2147483647.0;
  for (int i = 0; i < n; ++i) q[i] = small[i] ? q[i] : 0.0;
  for (int i = 0; i < n; ++i) r[i] = x[i] - static_cast<double>(static_cast<int32_t>(q[i])) * 0.2;
  for (int i = 0; i < n; ++i) margin[i] = 1e-12 * (1.0 + x[i]);
  for (int i = 0; i < n; ++i) {
    above_0[i] = r[i] > margin[i], below_threshold[i] = r[i] < 0.01 - margin[i];
    above_threshold[i] = r[i] > 0.01 + margin[i], below_period[i] = r[i] < 0.2 - margin[i];
  }
  for (int i = 0; i < n; ++i)
    seam[i] = !small[i] ? 2 : above_0[i] & below_threshold[i] ? 1 : above_threshold[i] & below_period[i] ? 0 : 2;
}
}  // namespace

namespace {
// What a plane block's pixels meet, as the pixel pass finds it: s from segment_hit's Floor and
// Ceiling cases (m < 0 on a floor segment, m > 0 on a ceiling one, so both quotients are
// finite), beyond reach nothing; PixelDepth of s·1/|horizontal|. Every value is computed and
// then selected (no branch); a depth outside [min, max] is converted as 0 (the conversion of
// any float is no defined int). Short loops, one select each: GCC vectorizes those, not a
// select after arithmetic in one loop.
struct PlaneHits {
  float s[kShadeBlock], d[kShadeBlock], depth[kShadeBlock];
  int32_t nothing[kShadeBlock], what[kShadeBlock];
  uint16_t mm[kShadeBlock];
};

[[gnu::always_inline]] inline void plane_hits(const int32_t* is_floor, const PlaneFrame& f, const float* slope,
                                              const float* inv_horizontal, PlaneHits& out) {
  constexpr int n = kShadeBlock;
  float* s = out.s;
  float* d = out.d;
  int32_t* nothing = out.nothing;
  // eye / −m on the floor, (wall_h − eye) / m on the ceiling: one division of the selected
  // operands, the same IEEE quotient as either.
  float numerator[n], denominator[n];
  const float above_eye = f.wall_h - f.eye;
  for (int i = 0; i < n; ++i) numerator[i] = is_floor[i] ? f.eye : above_eye;
  for (int i = 0; i < n; ++i) denominator[i] = -slope[i];
  for (int i = 0; i < n; ++i) denominator[i] = is_floor[i] ? denominator[i] : slope[i];
  for (int i = 0; i < n; ++i) s[i] = numerator[i] / denominator[i];
  for (int i = 0; i < n; ++i) nothing[i] = s[i] > f.reach;
  float d_in[n];
  int32_t in_range[n];
  uint16_t d_mm[n];
  for (int i = 0; i < n; ++i) d[i] = s[i] * inv_horizontal[i];
  for (int i = 0; i < n; ++i) in_range[i] = (d[i] >= f.min_depth) & (d[i] <= f.max_depth);
  for (int i = 0; i < n; ++i) d_in[i] = in_range[i] ? d[i] : 0.0f;
  for (int i = 0; i < n; ++i) d_mm[i] = static_cast<uint16_t>(d_in[i] * 1000.0f + 0.5f);
  for (int i = 0; i < n; ++i) out.depth[i] = nothing[i] ? 0.0f : d[i];
  for (int i = 0; i < n; ++i) out.mm[i] = nothing[i] | !in_range[i] ? 0 : d_mm[i];
  for (int i = 0; i < n; ++i) out.what[i] = nothing[i] ? kPixelNothing : is_floor[i] ? kPixelFloor : kPixelCeiling;
}

[[gnu::always_inline]] inline void store_plane_depths(const PlaneHits& hits, float* depth_m, uint16_t* depth_mm, int32_t* instance) {
  std::memcpy(depth_m, hits.depth, sizeof hits.depth);
  std::memcpy(depth_mm, hits.mm, sizeof hits.mm);
  std::memcpy(instance, hits.what, sizeof hits.what);
}
}  // namespace

// As the pixel pass: plane_hits; the hit (px, py); the floor's room colour and plank seams;
// then shade_block.
FSNAV_SHADE_BLOCK_CLONES void shade_plane_block(const PlaneColumns& columns, size_t first_column, const PlaneFrame& f,
                                                const float* slope, const float* inv_horizontal, uint8_t* rgb, float* depth_m,
                                                uint16_t* depth_mm, int32_t* instance) {
  constexpr int n = kShadeBlock;
  const int32_t* is_floor = columns.floor.data() + first_column;
  const double* dx = columns.dx.data() + first_column;
  const double* dy = columns.dy.data() + first_column;
  PlaneHits hits;
  plane_hits(is_floor, f, slope, inv_horizontal, hits);
  const int32_t* nothing = hits.nothing;
  float fog[n], shade[n], light[n], factor[n], d_fog[n], s_used[n];
  int32_t cell_row[n], cell_col[n], seam[n], cu[n], cv[n];
  double px[n], py[n], u[n], v[n];
  for (int i = 0; i < n; ++i) d_fog[i] = hits.d[i] < 8.0f ? hits.d[i] : 8.0f;
  for (int i = 0; i < n; ++i) d_fog[i] = 1.0f - 0.06f * d_fog[i];
  for (int i = 0; i < n; ++i) fog[i] = nothing[i] ? 1.0f : d_fog[i];
  for (int i = 0; i < n; ++i) s_used[i] = nothing[i] ? 0.0f : hits.s[i];  // nothing: any s in range of the int32 cells
  for (int i = 0; i < n; ++i) px[i] = f.agent_x + static_cast<double>(s_used[i]) * dx[i];
  for (int i = 0; i < n; ++i) py[i] = f.agent_y + static_cast<double>(s_used[i]) * dy[i];
  for (int i = 0; i < n; ++i) cell_row[i] = floor_to_int_select((py[i] - f.origin_y) / f.resolution);
  for (int i = 0; i < n; ++i) cell_col[i] = floor_to_int_select((px[i] - f.origin_x) / f.resolution);
  plank_seams(py, seam);
  for (int i = 0; i < n; ++i) u[i] = px[i] * 0.5, v[i] = py[i] * 4.0;
  for (int i = 0; i < n; ++i) u[i] = is_floor[i] ? u[i] : px[i], v[i] = is_floor[i] ? v[i] : py[i];
  float red[n], green[n], blue[n];
  for (int i = 0; i < n; ++i) {  // the room colours: a lookup per floor pixel
    building::Rgb colour = kCeilingColour;
    shade[i] = 1.0f;
    if (nothing[i]) {
      colour = kVoidColour;
    } else if (is_floor[i]) {
      const uint8_t room = f.rooms->get(cell_row[i], cell_col[i]);
      colour = f.room_colours[std::min<size_t>(room, f.room_colour_count - 1)];
      const bool at_seam = seam[i] == 2 ? remainder_below(std::abs(py[i]) + 1000.0, 0.2, 0.01) : seam[i] == 1;
      shade[i] = at_seam ? 0.6f : 0.75f;
    }
    red[i] = colour.r, green[i] = colour.g, blue[i] = colour.b;
  }
  for (int i = 0; i < n; ++i) cu[i] = floor_to_int_select(u[i] * 50), cv[i] = floor_to_int_select(v[i] * 50);
  for (int i = 0; i < n; ++i) light[i] = brightness(hash2(cu[i], cv[i]));
  for (int i = 0; i < n; ++i) light[i] = nothing[i] ? 1.0f : light[i];
  for (int i = 0; i < n; ++i) factor[i] = shade[i] * light[i] * fog[i];
  uint32_t words[n];
  rgb_words(red, green, blue, factor, words);
  store_rgb_words(words, n, rgb);
  store_plane_depths(hits, depth_m, depth_mm, instance);
}

FSNAV_SHADE_BLOCK_CLONES void plane_block_depths(const PlaneColumns& columns, size_t first_column, const PlaneFrame& f,
                                                 const float* slope, const float* inv_horizontal, float* depth_m,
                                                 uint16_t* depth_mm, int32_t* instance) {
  PlaneHits hits;
  plane_hits(columns.floor.data() + first_column, f, slope, inv_horizontal, hits);
  store_plane_depths(hits, depth_m, depth_mm, instance);
}

namespace {
// The constants of a face segment as the pixel pass would shade its pixels, or false when
// `segment` is none (RowBlocks::take).
bool face_of(const raycast::Segment& segment, const raycast::RayHits& ray, double reach, const std::vector<building::Rgb>& object_colours,
             FaceColumns::Face& out) {
  const raycast::PixelHit& hit = segment.fixed;
  if (segment.kind != raycast::SegmentKind::Fixed || !segment.same_depth || !hit.span || hit.s > reach) return false;
  if (hit.what != kPixelWall && hit.what < 0) return false;
  const bool wall = hit.what == kPixelWall, x = hit.face == raycast::Face::X;
  const double u = hit.span->u;
  out = {hit.s,
         wall ? u : u * 2.0,
         wall ? 1.0 : 2.0,
         wall ? (x ? 0.95f : 0.8f) : (x ? 0.85f : 0.7f),
         wall ? 0.08f : -std::numeric_limits<float>::infinity(),
         segment.depth.fog,
         segment.depth.m,
         segment.depth.mm,
         hit.what,
         wall ? ray.wall : object_colours[static_cast<size_t>(hit.what)]};
  return true;
}

// The first row of every segment of every column, with its column: visit(row, column).
template <class F>
void for_each_start(const raycast::ColumnSegments& segments, int width, int height, F visit) {
  for (int i = 0; i < width; ++i)
    for (const raycast::Segment* s = segments.column(i);; ++s) {
      visit(s == segments.column(i) ? 0 : (s - 1)->last_row + 1, i);
      if (s->last_row >= height - 1) break;
    }
}
}  // namespace

void RowBlocks::start(const raycast::ColumnSegments& segments, int width, int height) {
  kinds.resize(width);
  faces.resize(width);
  planes.resize(width);
  first_of_row.assign(static_cast<size_t>(height) + 1, 0);
  for_each_start(segments, width, height, [&](int row, int) { ++first_of_row[static_cast<size_t>(row) + 1]; });
  for (int j = 0; j < height; ++j) first_of_row[static_cast<size_t>(j) + 1] += first_of_row[static_cast<size_t>(j)];
  starting.resize(static_cast<size_t>(first_of_row.back()));
  next.assign(first_of_row.begin(), first_of_row.end() - 1);
  for_each_start(segments, width, height, [&](int row, int i) { starting[static_cast<size_t>(next[static_cast<size_t>(row)]++)] = i; });
}

void RowBlocks::take(int i, const raycast::Segment& segment, const raycast::RayHits& ray, double reach,
                     const std::vector<building::Rgb>& object_colours) {
  FaceColumns::Face face;
  if (face_of(segment, ray, reach, object_colours, face)) {
    faces.set(i, face);
    kinds.set(i, BlockKinds::Face);
  } else if (segment.kind == raycast::SegmentKind::Floor || segment.kind == raycast::SegmentKind::Ceiling) {
    planes.set(i, segment.kind == raycast::SegmentKind::Floor, ray.dx, ray.dy);
    kinds.set(i, BlockKinds::Plane);
  } else {
    kinds.set(i, BlockKinds::Other);
  }
}

}  // namespace fsnav::sim_bridge::shading
