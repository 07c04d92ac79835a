#include "fsnav/sim_bridge/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "column_segments.hpp"
#include "floor_cells.hpp"
#include "fsnav/building/categories.hpp"
#include "ray_hits.hpp"
#include "row_blocks.hpp"
#include "shading.hpp"

namespace fsnav::sim_bridge {

using raycast::Face;
using raycast::FloorCells;
using raycast::FloorCellsCache;
using raycast::PixelHit;
using raycast::RampSpan;
using raycast::RayHits;
using raycast::Span;
using shading::floor_to_int;
using shading::kCeilingColour;
using shading::kShadeBlock;
using shading::kStairColour;
using shading::kVoidColour;
using shading::kWallColour;
using shading::remainder_below;
using shading::RowSurfaces;
using shading::shade_block;
using shading::BlockKinds;
using shading::RowBlocks;
using shading::shade_face_block;
using shading::shade_plane_block;
using shading::face_block_depths;
using shading::plane_block_depths;
using shading::StairShading;

double CameraParams::fx() const { return 0.5 * width / std::tan(0.5 * hfov_rad); }

// Per-pixel ray geometry for one tilt: which horizontal ray the pixel follows, the slope
// of its 3-D direction (rise per horizontal metre) and 1/|horizontal part| (planar depth =
// horizontal distance × that, because the un-normalised direction has unit forward part).
struct Renderer::PixelRays {
  double max_angle = 0;  // horizontal rays span [-max_angle, max_angle] about the heading
  int ray_count = 0;
  std::vector<int32_t> ray;
  std::vector<float> slope;
  std::vector<float> inv_horizontal;
  std::vector<uint8_t> shown;  // by ray: 1 if some pixel follows it (a level camera's columns use about half)
  raycast::ColumnRuns runs;  // the columns' stretches along one ray (column_segments.hpp)
};

namespace {

// Horizontal reach that can still give depth ≤ max at the image corners.
constexpr double kReachFactor = 1.6;

// Walls reach this far below the floor, so that the opening of a descending ramp is closed.
constexpr float kWallBelowFloor = 100.0f;

// A ramp on the rendered floor: its footprint frame and its height relative to that floor.
struct FloorRamp {
  const building::Stair* stair;
  int32_t what;
  double axis_x, axis_y;  // unit vector bottom → top
  double length;
  double h_bottom, rise;  // height at the bottom relative to the floor, and bottom → top rise
};

std::vector<FloorRamp> ramps_on(const building::Building& building, const building::Floor& floor) {
  std::vector<FloorRamp> out;
  for (size_t k = 0; k < building.stairs.size(); ++k) {
    const building::Stair& s = building.stairs[k];
    if (s.lower_floor != floor.index && s.upper_floor != floor.index) continue;
    const building::Floor* lower = building.floor(s.lower_floor);
    const building::Floor* upper = building.floor(s.upper_floor);
    const double length = s.length();
    if (!lower || !upper || length <= 0) continue;
    const double rise = upper->elevation_m - lower->elevation_m;
    out.push_back({&s, kPixelStairs - static_cast<int32_t>(k), (s.top_x - s.bottom_x) / length,
                   (s.top_y - s.bottom_y) / length, length, s.lower_floor == floor.index ? 0.0 : -rise, rise});
  }
  return out;
}

// The part of a ray (origin o, direction d) over a ramp's footprint, as a RampSpan.
bool cross_ramp(double ox, double oy, double dx, double dy, const FloorRamp& r, RampSpan& out) {
  const double rx = ox - r.stair->bottom_x, ry = oy - r.stair->bottom_y;
  // Along (u) and lateral (v) coordinates of the footprint, each linear in s.
  const double u0 = rx * r.axis_x + ry * r.axis_y, du = dx * r.axis_x + dy * r.axis_y;
  const double v0 = -rx * r.axis_y + ry * r.axis_x, dv = -dx * r.axis_y + dy * r.axis_x;
  double t0 = 0, t1 = 1e30;
  auto clip = [&](double p0, double dp, double lo, double hi) {
    if (std::abs(dp) < 1e-12) return p0 >= lo && p0 <= hi;
    double a = (lo - p0) / dp, c = (hi - p0) / dp;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a), t1 = std::min(t1, c);
    return t0 <= t1;
  };
  const double half = 0.5 * r.stair->width_m;
  if (!clip(u0, du, 0.0, r.length) || !clip(v0, dv, -half, half)) return false;
  const double per_m = r.rise / r.length;
  out = {static_cast<float>(t0), static_cast<float>(t1), static_cast<float>(r.h_bottom + per_m * u0),
         static_cast<float>(per_m * du), r.what};
  return true;
}

// 2-D slab test of a ray (origin o, direction d) against a box; false when missed.
bool slab(double ox, double oy, double dx, double dy, const building::ObjectBox& b, double& s_in, double& s_out, Face& face) {
  double t0 = -1e30, t1 = 1e30;
  Face entry = Face::X;
  auto axis = [&](double o, double d, double lo, double hi, Face f) {
    if (std::abs(d) < 1e-12) return o >= lo && o <= hi;
    double a = (lo - o) / d, c = (hi - o) / d;
    if (a > c) std::swap(a, c);
    if (a > t0) t0 = a, entry = f;
    t1 = std::min(t1, c);
    return true;
  };
  if (!axis(ox, dx, b.x_min, b.x_max, Face::X) || !axis(oy, dy, b.y_min, b.y_max, Face::Y)) return false;
  if (t1 < std::max(t0, 0.0)) return false;
  s_in = std::max(t0, 0.0), s_out = t1, face = entry;
  return true;
}

// The pixel pass of the pixels that are not in row blocks (row_blocks.hpp): what a pixel
// meets, its depths and instance, and its surface fields in the row for shade_block. Pointers
// taken once per frame (see RowSurfaces::Writer).
struct PixelPass {
  const raycast::ColumnSegments& segments;
  const RayHits* ray_hits;
  const int32_t* ray_of;
  const float* slope;
  const float* inv_horizontal;
  float eye, wall_h, min_depth, max_depth;
  double reach;
  bool with_colour;  // false: depths and instances only (ColourPass::Deferred)
  uint16_t* depth_mm;
  float* depth_m;
  int32_t* instance;
  RowSurfaces::Writer row;
  const AgentState& agent;
  const building::Floor& floor;
  const std::vector<building::Rgb>& room_colours;
  const std::vector<StairShading>& stairs;
  const std::vector<building::Rgb>& object_colours;

  // Pixel k of the frame, column i of its row, in `segment`.
  void pixel(int i, size_t k, const raycast::Segment& segment) const {
    const RayHits& ray = ray_hits[ray_of[k]];
    const float m = slope[k];
    const PixelHit hit = raycast::segment_hit(segments, segment, ray, eye, m, wall_h);
    const float best = hit.s;
    const int32_t what = hit.what;
    if (what == kPixelNothing || best > reach) {
      depth_mm[k] = 0;
      depth_m[k] = 0.0f;
      instance[k] = kPixelNothing;
      if (with_colour) row.set(i, 0, 0, 1.0f, 1.0f, kVoidColour, false);
      return;
    }
    const raycast::PixelDepth depth =
        segment.same_depth ? segment.depth : raycast::PixelDepth(best * inv_horizontal[k], min_depth, max_depth);
    depth_m[k] = depth.m;
    depth_mm[k] = depth.mm;
    instance[k] = what;
    if (!with_colour) return;
    const float pz = eye + m * best;
    const float fog = depth.fog;
    if (what == kPixelWall) {  // the most common, and the one that needs no (px, py)
      const float shade = (hit.face == Face::X ? 0.95f : 0.8f) * (pz < 0.08f ? 0.55f : 1.0f);  // skirting
      row.set(i, hit.span->u, pz, shade, fog, ray.wall, true);
      return;
    }
    const double px = agent.x + best * ray.dx, py = agent.y + best * ray.dy;
    if (what == kPixelFloor) {
      // As GridTransform::world_to_cell, with the integer floor that needs no library call.
      const int cell_row = floor_to_int((py - floor.grid.origin_y) / floor.grid.resolution);
      const int cell_col = floor_to_int((px - floor.grid.origin_x) / floor.grid.resolution);
      const uint8_t room = floor.rooms.get(cell_row, cell_col);
      // Planks 0.2 m wide along x with seams.
      const bool seam = remainder_below(std::abs(py) + 1000.0, 0.2, 0.01);
      row.set(i, px * 0.5, py * 4.0, seam ? 0.6f : 0.75f, fog, room_colours[std::min<size_t>(room, room_colours.size() - 1)], true);
    } else if (what == kPixelCeiling) {
      row.set(i, px, py, 1.0f, fog, kCeilingColour, true);
    } else if (const int stair = stair_at_pixel(what); stair >= 0) {
      row.set(i, 0, 0, stairs[static_cast<size_t>(stair)].shade(floor.elevation_m, px, py, pz), fog, kStairColour, false);
    } else {
      const Face face = hit.face;
      const bool flat = face == Face::Top || face == Face::Bottom;
      const float shade = face == Face::Top ? 1.0f : face == Face::X ? 0.85f : face == Face::Bottom ? 0.5f : 0.7f;
      row.set(i, (flat ? px : hit.span->u) * 2.0, (flat ? py : pz) * 2.0, shade, fog, object_colours[static_cast<size_t>(what)], true);
    }
  }
};

}  // namespace

Renderer::Renderer(const building::Building& building, CameraParams camera)
    : building_(building), camera_(camera), scratch_(std::make_unique<Scratch>()) {
  for (const building::ObjectBox& o : building_.objects) object_colours_.push_back(building::category_colour(o.category));
}
Renderer::~Renderer() = default;

const Renderer::PixelRays& Renderer::rays_for_tilt(double tilt) const {
  const long key = std::lround(tilt * 1e6);
  auto& slot = rays_by_tilt_[key];
  if (slot) return *slot;
  auto rays = std::make_unique<PixelRays>();
  const int w = camera_.width, h = camera_.height;
  const double fx = camera_.fx(), ct = std::cos(tilt), st = std::sin(tilt);
  std::vector<double> angle(static_cast<size_t>(w) * h);
  rays->slope.resize(angle.size());
  rays->inv_horizontal.resize(angle.size());
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double a = (i + 0.5 - camera_.cx()) / fx, v = (j + 0.5 - camera_.cy()) / fx;
      // direction = forward + a·right − v·up; its forward-horizontal part and vertical part:
      const double along = std::max(ct + v * st, 1e-4);
      const double horizontal = std::hypot(along, a);
      const size_t k = static_cast<size_t>(j) * w + i;
      angle[k] = std::atan2(a, along);  // positive = to the right
      rays->slope[k] = static_cast<float>((st - v * ct) / horizontal);
      rays->inv_horizontal[k] = static_cast<float>(1.0 / horizontal);
      rays->max_angle = std::max(rays->max_angle, std::abs(angle[k]));
    }
  // Half a column of angular resolution: at 5 m that is under 3 mm sideways.
  const double step = camera_.hfov_rad / w / 2.0;
  rays->ray_count = static_cast<int>(std::ceil(2 * rays->max_angle / step)) + 1;
  rays->ray.resize(angle.size());
  for (size_t k = 0; k < angle.size(); ++k)
    rays->ray[k] = static_cast<int32_t>(std::lround((angle[k] + rays->max_angle) / (2 * rays->max_angle) * (rays->ray_count - 1)));
  rays->shown.assign(static_cast<size_t>(rays->ray_count), 0);
  for (const int32_t r : rays->ray) rays->shown[static_cast<size_t>(r)] = 1;
  rays->runs = raycast::ColumnRuns::of(rays->ray.data(), rays->slope.data(), rays->inv_horizontal.data(), w, h);
  slot = std::move(rays);
  return *slot;
}

// Reused across frames so that a frame allocates nothing once the sizes are known.
struct Renderer::Scratch {
  std::vector<RayHits> hits;
  FloorCellsCache floor_cells;
  std::vector<int> met;       // objects already tested by the current ray
  std::vector<building::Rgb> room_colours;  // by room index of the rendered floor; the last entry is "none"
  RowSurfaces row;                // the shading of one image row, between the two passes
  std::vector<StairShading> stairs;  // by index of Building::stairs
  raycast::ColumnSegments segments;  // what each column's pixels can meet, by stretches of rows
  std::vector<const raycast::Segment*> segment_of_column;  // the current row's, column by column
  RowBlocks blocks;  // the current row's segments, column by column, for the row blocks
  uint64_t renders = 0;  // renders so far: the latest one's number
  AgentState agent;      // the latest render's, for colour()
};

Frame Renderer::render(const AgentState& agent) const {
  Frame frame;
  render(agent, frame);
  return frame;
}

void Renderer::march_rays(const AgentState& agent, const building::Floor& floor, const PixelRays& rays, Frame& frame) const {
  Scratch& scratch = *scratch_;
  const double res = floor.grid.resolution;
  const float wall_h = static_cast<float>(building_.wall_height_m);
  const double reach = camera_.max_depth_m * kReachFactor;
  const std::vector<FloorRamp> ramps = ramps_on(building_, floor);
  scratch.hits.resize(static_cast<size_t>(rays.ray_count));
  frame.seen_cells.clear();
  std::vector<building::Rgb>& room_colours = scratch.room_colours;  // as room_colour(Floor::room_at(cell)) by room index
  room_colours.clear();
  for (const std::string& room : floor.room_types) room_colours.push_back(building::room_colour(room));
  room_colours.push_back(building::room_colour("none"));  // indices beyond room_types
  FloorCells& cells = scratch.floor_cells.of(floor);
  uint8_t* const flags = cells.flags.data();
  const double max_depth = camera_.max_depth_m;
  const building::Rgb wall_base = kWallColour;
  for (int n = 0; n < rays.ray_count; ++n) {
    const double phi = -rays.max_angle + 2 * rays.max_angle * n / std::max(1, rays.ray_count - 1);
    const double heading = agent.yaw - phi;
    const double dx = std::cos(heading), dy = std::sin(heading);
    RayHits& out = scratch.hits[static_cast<size_t>(n)];
    out.spans.clear();
    out.ramps.clear();
    out.last_free = {-1, -1};
    out.dx = dx, out.dy = dy;
    const bool in_view = std::abs(phi) <= 0.5 * camera_.hfov_rad;
    // A ray no pixel follows only marks the cells it sees: no farther than max_depth, and
    // nothing of what it meets is kept.
    const bool shown = rays.shown[static_cast<size_t>(n)];
    if (!shown && !in_view) continue;
    // DDA through the cells; s is the horizontal distance where the ray enters a cell.
    const double gx = (agent.x - floor.grid.origin_x) / res, gy = (agent.y - floor.grid.origin_y) / res;
    int col = static_cast<int>(std::floor(gx)), row = static_cast<int>(std::floor(gy));
    const int sc = dx > 0 ? 1 : -1, sr = dy > 0 ? 1 : -1;
    const double tdx = std::abs(dx) > 1e-12 ? res / std::abs(dx) : 1e30, tdy = std::abs(dy) > 1e-12 ? res / std::abs(dy) : 1e30;
    double tmx = std::abs(dx) > 1e-12 ? ((dx > 0 ? col + 1 - gx : gx - col) * tdx) : 1e30;
    double tmy = std::abs(dy) > 1e-12 ? ((dy > 0 ? row + 1 - gy : gy - row) * tdy) : 1e30;
    double s = 0;
    Face face = Face::X;
    scratch.met.clear();
    // The cell's index in the floor's masks and in its FloorCells (one wider on every side),
    // kept along as the ray steps; the first cell is tested the long way (it may lie anywhere).
    const bool starts_inside = floor.navigable.inside(row, col);
    size_t k = starts_inside ? static_cast<size_t>(row) * floor.cols() + col : 0;
    size_t p = starts_inside ? cells.index(row, col) : 0;
    const ptrdiff_t k_row = sr * floor.cols(), p_row = sr * cells.stride;
    while (starts_inside && s < reach && (shown || s <= max_depth)) {
      const uint8_t cell = flags[p];
      if (cell & FloorCells::kOutside) break;
      if (cell & FloorCells::kSolid) {
        const double hx = agent.x + s * dx, hy = agent.y + s * dy;
        out.spans.push_back({static_cast<float>(s), static_cast<float>(s), -kWallBelowFloor, wall_h, kPixelWall, face,
                             static_cast<float>(face == Face::X ? hy : hx)});
        break;
      }
      if (in_view && !(cell & FloorCells::kSeen) && s <= max_depth) {
        flags[p] = cell | FloorCells::kSeen;
        frame.seen_cells.push_back({row, col});
      }
      // Floor::objects_at without its call and bounds check (the cell is inside).
      const std::span<const int> objects = shown && (cell & FloorCells::kObjects)
                                               ? std::span<const int>(floor.slot_objects[static_cast<size_t>(floor.object_slot[k])])
                                               : std::span<const int>();
      for (int j : objects) {
        if (std::find(scratch.met.begin(), scratch.met.end(), j) != scratch.met.end()) continue;
        scratch.met.push_back(j);
        const building::ObjectBox& b = building_.objects[static_cast<size_t>(j)];
        double s_in, s_out;
        Face f;
        if (!slab(agent.x, agent.y, dx, dy, b, s_in, s_out, f)) continue;
        const double ux = agent.x + s_in * dx, uy = agent.y + s_in * dy;
        out.spans.push_back({static_cast<float>(s_in), static_cast<float>(s_out), static_cast<float>(b.z_min),
                             static_cast<float>(b.z_max), j, f, static_cast<float>(f == Face::X ? uy : ux)});
      }
      out.last_free = {row, col};
      if (tmx < tmy) {
        s = tmx, tmx += tdx, col += sc, face = Face::X, k += sc, p += sc;
      } else {
        s = tmy, tmy += tdy, row += sr, face = Face::Y, k += k_row, p += p_row;
      }
    }
    if (!shown) {
      out.spans.clear();  // a wall it may have met
      continue;
    }
    // Ramps before the end of the march (a wall, the map's edge or the reach).
    for (const FloorRamp& r : ramps) {
      RampSpan span;
      if (cross_ramp(agent.x, agent.y, dx, dy, r, span) && span.s_in <= s) out.ramps.push_back(span);
    }
    // Walls take half the tint of the room the ray last crossed.
    out.wall = wall_base;
    if (out.last_free.row >= 0) {
      const uint8_t room = floor.rooms.get(out.last_free.row, out.last_free.col);
      const building::Rgb tint = room_colours[std::min<size_t>(room, room_colours.size() - 1)];
      out.wall = building::Rgb{static_cast<uint8_t>((wall_base.r + tint.r) / 2), static_cast<uint8_t>((wall_base.g + tint.g) / 2),
                     static_cast<uint8_t>((wall_base.b + tint.b) / 2)};
    }
  }
  for (const Cell& c : frame.seen_cells) flags[cells.index(c.row, c.col)] &= static_cast<uint8_t>(~FloorCells::kSeen);  // clear again
}

void Renderer::render(const AgentState& agent, Frame& frame, ColourPass colour_pass) const {
  const building::Floor& floor = *building_.floor(agent.floor);
  const PixelRays& rays = rays_for_tilt(agent.tilt);
  const float eye = static_cast<float>(camera_.height_m + agent.z - floor.elevation_m);
  march_rays(agent, floor, rays, frame);
  scratch_->segments.build(rays.runs, scratch_->hits,
                           {rays.slope.data(), rays.inv_horizontal.data(), camera_.width, eye,
                            static_cast<float>(building_.wall_height_m), static_cast<float>(camera_.min_depth_m),
                            static_cast<float>(camera_.max_depth_m)});
  scratch_->agent = agent;
  ++scratch_->renders;
  const bool now = colour_pass == ColourPass::Now;
  frame.deferred = now ? Frame::DeferredColour{} : Frame::DeferredColour{this, scratch_->renders};
  row_pass(agent, frame, now);
}

std::optional<std::string> Renderer::colour(Frame& frame) const {
  if (!frame.colour_pending()) return "the frame's colour is not pending (it was rendered with ColourPass::Now)";
  if (frame.deferred.renderer != this) return "the frame was rendered by another renderer";
  if (frame.deferred.render != scratch_->renders) return "the renderer has rendered another frame since (it holds that one's rays)";
  row_pass(scratch_->agent, frame, true);
  frame.deferred = {};
  return std::nullopt;
}

// The row pass reads only the march's rays and segments (kept in scratch_), the camera and
// the agent, so colour() can run it again for the same frame.
void Renderer::row_pass(const AgentState& agent, Frame& frame, bool with_colour) const {
  const building::Floor& floor = *building_.floor(agent.floor);
  const PixelRays& rays = rays_for_tilt(agent.tilt);
  const int w = camera_.width, h = camera_.height;
  const float wall_h = static_cast<float>(building_.wall_height_m);
  const float eye = static_cast<float>(camera_.height_m + agent.z - floor.elevation_m);
  const double reach = camera_.max_depth_m * kReachFactor;
  const std::vector<RayHits>& hits = scratch_->hits;
  const raycast::ColumnSegments& segments = scratch_->segments;
  const float min_depth = static_cast<float>(camera_.min_depth_m), max_depth = static_cast<float>(camera_.max_depth_m);
  std::vector<const raycast::Segment*>& segment_of_column = scratch_->segment_of_column;
  segment_of_column.resize(static_cast<size_t>(w));
  for (int i = 0; i < w; ++i) segment_of_column[static_cast<size_t>(i)] = segments.column(i);
  const std::vector<building::Rgb>& room_colours = scratch_->room_colours;  // march_rays' table
  std::vector<StairShading>& stairs = scratch_->stairs;
  stairs.clear();
  for (const building::Stair& s : building_.stairs) stairs.emplace_back(building_, s);

  if (frame.rgb.width != w || frame.rgb.height != h || frame.rgb.channels != 3) frame.rgb = make_image(w, h, 3);
  // Every pixel of every output is written below (no clearing pass).
  const size_t pixels = static_cast<size_t>(w) * h;
  frame.depth_mm.resize(pixels);
  frame.depth_m.resize(pixels);
  frame.instance.resize(pixels);
  RowSurfaces& row_surfaces = scratch_->row;
  row_surfaces.resize(w);
  const RayHits* const ray_hits = hits.data();
  const int32_t* const ray_of = rays.ray.data();
  const float* const slope = rays.slope.data();
  const float* const inv_horizontal = rays.inv_horizontal.data();
  uint16_t* const depth_mm = frame.depth_mm.data();
  float* const depth_m = frame.depth_m.data();
  int32_t* const instance = frame.instance.data();
  const PixelPass pass{segments,  ray_hits, ray_of,  slope,    inv_horizontal,        eye,   wall_h, min_depth,
                       max_depth, reach,    with_colour, depth_mm, depth_m,               instance, row_surfaces.writer(), agent,
                       floor,     room_colours, stairs, object_colours_};
  RowBlocks& blocks = scratch_->blocks;
  blocks.start(segments, w, h);
  const shading::PlaneFrame plane{eye,          wall_h,          min_depth,         max_depth,         reach,
                                  agent.x,      agent.y,         floor.grid.origin_x, floor.grid.origin_y, floor.grid.resolution,
                                  &floor.rooms, room_colours.data(), room_colours.size()};
  for (int j = 0; j < h; ++j) {
    const size_t row_start = static_cast<size_t>(j) * w;
    for (int32_t e = blocks.first_of_row[static_cast<size_t>(j)]; e < blocks.first_of_row[static_cast<size_t>(j) + 1]; ++e) {
      const int i = blocks.starting[static_cast<size_t>(e)];  // a column whose segment begins on this row
      const raycast::Segment*& segment = segment_of_column[static_cast<size_t>(i)];
      if (j > 0) ++segment;
      blocks.take(i, *segment, ray_hits[ray_of[row_start + i]], reach, object_colours_);
    }
    uint8_t* out = frame.rgb.at(j, 0);
    for (int block = 0; block < w; block += kShadeBlock) {
      const int count = std::min(kShadeBlock, w - block);
      const size_t k = row_start + static_cast<size_t>(block);
      const size_t first = static_cast<size_t>(block);
      if (count == kShadeBlock && blocks.kinds.all(block, BlockKinds::Face)) {
        if (with_colour)
          shade_face_block(blocks.faces, first, slope + k, eye, out + 3 * block, depth_m + k, depth_mm + k, instance + k);
        else
          face_block_depths(blocks.faces, first, depth_m + k, depth_mm + k, instance + k);
        continue;
      }
      if (count == kShadeBlock && blocks.kinds.all(block, BlockKinds::Plane)) {
        if (with_colour)
          shade_plane_block(blocks.planes, first, plane, slope + k, inv_horizontal + k, out + 3 * block, depth_m + k,
                            depth_mm + k, instance + k);
        else
          plane_block_depths(blocks.planes, first, plane, slope + k, inv_horizontal + k, depth_m + k, depth_mm + k, instance + k);
        continue;
      }
      for (int i = block; i < block + count; ++i) pass.pixel(i, row_start + i, *segment_of_column[static_cast<size_t>(i)]);
      if (with_colour) shade_block(row_surfaces, first, count, out + 3 * block);
    }
  }
}

}  // namespace fsnav::sim_bridge
