#pragma once
// The renderer's first pass by column stretches: down a stretch of an image column whose
// pixels follow one horizontal ray with slopes that never increase, each test first_hit
// makes of a span (the ray's height where it enters a box or wall within the box's heights,
// above it and coming down onto its top, below it and going up to its bottom) changes its
// outcome once at most. So a few bisections per span and stretch find the rows where each
// span can be met at all and how; a pixel then tests only those spans, in the same order
// with the same float expressions: the same hit, bit for bit. Private to the sim.
#include <cstdint>
#include <vector>

#include "ray_hits.hpp"

namespace fsnav::sim_bridge::raycast {

// Rows [first_row, last_row] of one column follow horizontal ray `ray` with non-increasing
// slopes (long: worth the bisections), or are a stretch of short such runs.
struct ColumnRun {
  int first_row, last_row;
  int32_t ray;  // -1 for a stretch of short runs
  bool level;   // every row's 1/|horizontal part| is the same (a level camera's columns)
};

// The runs of every column for one tilt (cached with the tilt's pixel rays).
struct ColumnRuns {
  std::vector<ColumnRun> runs;           // column by column, top to bottom
  std::vector<int32_t> first_of_column;  // index into runs; width + 1 entries

  // The per-pixel rays, slopes and 1/|horizontal part|, row-major width × height.
  static ColumnRuns of(const int32_t* ray, const float* slope, const float* inv_horizontal, int width, int height);
};

// How a pixel's ray meets a span on a segment's rows: where it enters (the span's face), or
// coming down onto its top, or up onto its bottom (boxes only).
enum class Contact : uint8_t { Enter, Top, Bottom };

struct Candidate {
  const Span* span;
  Contact contact;
};

// What the pixels of a segment meet: found per pixel by the whole first_hit (stretches of
// short runs, rays that cross a ramp) or by the segment's candidates; or known for the
// whole segment: one span's face (`fixed`), the floor, the ceiling.
enum class SegmentKind : uint8_t { Generic, Candidates, Fixed, Floor, Ceiling };

// A pixel's planar depth, as the depth images hold it, and the fog it gives.
struct PixelDepth {
  float m = 0;     // depth_m
  uint16_t mm = 0;  // depth_mm: 0 outside [min, max]
  float fog = 1;

  PixelDepth() = default;
  PixelDepth(float depth, float min_depth, float max_depth)
      : m(depth),
        // Rounds like std::lround for these positive depths (x + 0.5 is exact below 2^22 mm).
        mm(depth >= min_depth && depth <= max_depth ? static_cast<uint16_t>(depth * 1000.0f + 0.5f) : 0),
        fog(1.0f - 0.06f * (depth < 8.0f ? depth : 8.0f)) {}  // std::min, as one instruction
};

// Rows of one column, up to last_row, whose pixels find what they meet the same way.
struct Segment {
  int last_row;
  SegmentKind kind;
  bool same_depth;  // kind Fixed down a level column: every pixel's depth is `depth`
  int32_t first_candidate;
  int32_t candidate_count;
  PixelHit fixed;  // kind Fixed
  PixelDepth depth;
};

// What the segments are built from: the frame's per-pixel slopes and 1/|horizontal part|
// (row-major, `width` wide), the eye's height and the ceiling's above the floor, and the
// depth range of the depth image.
struct FrameRays {
  const float* slope;
  const float* inv_horizontal;
  int width;
  float eye, wall_h;
  float min_depth, max_depth;
};

class ColumnSegments {
 public:
  // The segments of every column for one frame: `hits` by ray, `slope` as in ColumnRuns::of.
  void build(const ColumnRuns& runs, const std::vector<RayHits>& hits, const FrameRays& frame);
  // The first segment of column i; the next ones follow it in memory.
  const Segment* column(int i) const { return &segments_[static_cast<size_t>(first_of_column_[static_cast<size_t>(i)])]; }
  const Candidate* candidates(const Segment& s) const { return candidates_.data() + s.first_candidate; }

 private:
  void add_run(const ColumnRun& run, const RayHits& ray, int column);
  void add_generic(int last_row, bool continues_generic);
  void add_resolved(int first, int last, const ColumnRun& run, int column, const PixelHit& span_hit);
  void add_candidates(int first, int last, const ColumnRun& run, int column, const RayHits& ray, int32_t begin, int32_t count);
  void add_fixed(int first, int last, const ColumnRun& run, int column, const PixelHit& hit);
  float slope_at(int row, int column) const { return frame_.slope[static_cast<size_t>(row) * frame_.width + column]; }
  template <class Predicate>
  int first_where(int first, int last, int column, Predicate holds) const;

  FrameRays frame_{};  // of the frame being built

  std::vector<Segment> segments_;
  std::vector<int32_t> first_of_column_;
  std::vector<Candidate> candidates_;
  struct Interval {
    int first, last;  // rows, inclusive
    Candidate candidate;
  };
  std::vector<Interval> intervals_;  // of the run being added, in span order
  std::vector<int> cuts_;            // where the run's candidates change
};

// first_hit for a pixel of a Candidates segment: only the segment's candidates (the other
// spans cannot be met at this pixel), in span order, and the ray crosses no ramp.
inline PixelHit candidates_hit(const RayHits& ray, const Candidate* c, int count, float eye, float m, float wall_h) {
  PixelHit hit;
  for (int q = 0; q < count; ++q) {
    const Span& sp = *c[q].span;
    if (sp.s_in >= hit.s) continue;
    float s_hit = sp.s_in;
    Face f = sp.face;
    if (c[q].contact == Contact::Top) {
      s_hit = (sp.z1 - eye) / m, f = Face::Top;
    } else if (c[q].contact == Contact::Bottom) {
      s_hit = (sp.z0 - eye) / m, f = Face::Bottom;
    }
    if (s_hit >= 0 && s_hit < hit.s) hit.s = s_hit, hit.span = &sp, hit.face = f;
  }
  if (hit.span) hit.what = hit.span->object;
  floor_or_ceiling(ray, eye, m, wall_h, hit);
  return hit;
}

// first_hit for a pixel of segment `s` (ray and slope m as first_hit's).
[[gnu::always_inline]] inline PixelHit segment_hit(const ColumnSegments& segments, const Segment& s, const RayHits& ray, float eye, float m,
                                                   float wall_h) {
  // Most common first (a level frame's walls), as tests: a switch compiles to an indirect jump.
  if (s.kind == SegmentKind::Fixed) return s.fixed;
  if (s.kind == SegmentKind::Floor) return {eye / -m, kPixelFloor, nullptr, Face::X};
  if (s.kind == SegmentKind::Ceiling) return {(wall_h - eye) / m, kPixelCeiling, nullptr, Face::X};
  if (s.kind == SegmentKind::Candidates) return candidates_hit(ray, segments.candidates(s), s.candidate_count, eye, m, wall_h);
  return first_hit(ray, eye, m, wall_h);
}

}  // namespace fsnav::sim_bridge::raycast
