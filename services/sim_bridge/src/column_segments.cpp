#include "column_segments.hpp"

#include <algorithm>

namespace fsnav::sim_bridge::raycast {

namespace {
// Shorter runs are tested pixel by pixel: a span's bisections would cost more than its tests.
constexpr int kMinRun = 8;
}  // namespace

// The first row of [first, last] of `column` where `holds` (false above it, true from it
// down), or last + 1. Down a run the slope m never increases, so neither does eye + m·s for
// s ≥ 0, nor c / m for c < 0 and m < 0, nor c / m for c > 0 and m > 0: every predicate
// below is a threshold in m, and a bisection finds it.
template <class Predicate>
int ColumnSegments::first_where(int first, int last, int column, Predicate holds) const {
  int lo = first, hi = last + 1;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (holds(frame_.slope[static_cast<size_t>(mid) * frame_.width + column]))
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

ColumnRuns ColumnRuns::of(const int32_t* ray, const float* slope, const float* inv_horizontal, int width, int height) {
  ColumnRuns out;
  out.first_of_column.reserve(static_cast<size_t>(width) + 1);
  for (int i = 0; i < width; ++i) {
    out.first_of_column.push_back(static_cast<int32_t>(out.runs.size()));
    auto at = [&](int j) { return static_cast<size_t>(j) * width + i; };
    for (int j = 0; j < height; ++j) {
      const int first = j;
      while (j + 1 < height && ray[at(j + 1)] == ray[at(first)] && slope[at(j + 1)] <= slope[at(j)]) ++j;
      const bool long_run = j - first + 1 >= kMinRun;
      const bool after_short = out.runs.size() > static_cast<size_t>(out.first_of_column.back()) && out.runs.back().ray < 0;
      bool level = true;
      for (int r = first + 1; r <= j; ++r) level = level && inv_horizontal[at(r)] == inv_horizontal[at(first)];
      if (long_run)
        out.runs.push_back({first, j, ray[at(first)], level});
      else if (after_short)
        out.runs.back().last_row = j;
      else
        out.runs.push_back({first, j, -1, false});
    }
  }
  out.first_of_column.push_back(static_cast<int32_t>(out.runs.size()));
  return out;
}

void ColumnSegments::build(const ColumnRuns& runs, const std::vector<RayHits>& hits, const FrameRays& frame) {
  frame_ = frame;
  const int width = frame.width;
  segments_.clear();
  candidates_.clear();
  first_of_column_.resize(static_cast<size_t>(width));
  for (int i = 0; i < width; ++i) {
    first_of_column_[static_cast<size_t>(i)] = static_cast<int32_t>(segments_.size());
    for (int32_t r = runs.first_of_column[static_cast<size_t>(i)]; r < runs.first_of_column[static_cast<size_t>(i) + 1]; ++r) {
      const ColumnRun& run = runs.runs[static_cast<size_t>(r)];
      const bool in_column = segments_.size() > static_cast<size_t>(first_of_column_[static_cast<size_t>(i)]);
      if (run.ray < 0 || !hits[static_cast<size_t>(run.ray)].ramps.empty())
        add_generic(run.last_row, in_column && segments_.back().kind == SegmentKind::Generic);
      else
        add_run(run, hits[static_cast<size_t>(run.ray)], i);
    }
  }
}

void ColumnSegments::add_generic(int last_row, bool continues_generic) {
  if (continues_generic)
    segments_.back().last_row = last_row;
  else
    segments_.push_back({last_row, SegmentKind::Generic, false, 0, 0, {}, {}});
}

void ColumnSegments::add_run(const ColumnRun& run, const RayHits& ray, int column) {
  const int r0 = run.first_row, r1 = run.last_row;
  const float eye = frame_.eye;
  auto where = [&](auto holds) { return first_where(r0, r1, column, holds); };
  intervals_.clear();
  for (const Span& sp : ray.spans) {
    // As first_hit: the height where the ray enters, and where it comes down to the top or
    // up to the bottom (z1 < eye when it is above the top going down, z0 > eye below going up).
    const int inside = where([&](float m) { return eye + m * sp.s_in <= sp.z1; });
    const int below = where([&](float m) { return eye + m * sp.s_in < sp.z0; });
    const bool box = sp.object != kPixelWall;
    if (box) {
      const int onto_top = where([&](float m) { return m < 0 && (sp.z1 - eye) / m <= sp.s_out; });
      if (onto_top < inside) intervals_.push_back({onto_top, inside - 1, {&sp, Contact::Top}});
    }
    if (inside < below) intervals_.push_back({inside, below - 1, {&sp, Contact::Enter}});
    if (box) {
      const int past_bottom = where([&](float m) { return !(m > 0 && (sp.z0 - eye) / m <= sp.s_out); });
      if (below < past_bottom) intervals_.push_back({below, past_bottom - 1, {&sp, Contact::Bottom}});
    }
  }
  cuts_.assign({r0, r1 + 1});
  for (const Interval& iv : intervals_) cuts_.push_back(iv.first), cuts_.push_back(iv.last + 1);
  std::sort(cuts_.begin(), cuts_.end());
  cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
  for (size_t c = 0; c + 1 < cuts_.size(); ++c) {
    const int first = cuts_[c];
    const auto begin = static_cast<int32_t>(candidates_.size());
    for (const Interval& iv : intervals_)
      if (iv.first <= first && first <= iv.last) candidates_.push_back(iv.candidate);
    const auto count = static_cast<int32_t>(candidates_.size()) - begin;
    const int last = cuts_[c + 1] - 1;
    // One face to enter: candidates_hit takes it whatever the slope (its distance is within [0, 1e30)).
    const Span* only_face = count == 1 && candidates_.back().contact == Contact::Enter ? candidates_.back().span : nullptr;
    if (count == 0) {
      add_resolved(first, last, run, column, PixelHit{});
    } else if (only_face && only_face->s_in >= 0 && only_face->s_in < PixelHit{}.s) {
      add_resolved(first, last, run, column, PixelHit{only_face->s_in, only_face->object, only_face, only_face->face});
    } else {
      add_candidates(first, last, run, column, ray, begin, count);
    }
  }
}

// Rows whose pixels test `count` candidates from `begin`: each row's hit by candidates_hit
// itself, and the rows that meet a face where they enter it (at the span's s_in, whatever
// the slope), the floor or the ceiling become Fixed, Floor and Ceiling segments (whose
// segment_hit gives those rows the same distance, what, span and face: for the floor and
// the ceiling, what the pixel pass reads of them); the rest stay Candidates.
void ColumnSegments::add_candidates(int first, int last, const ColumnRun& run, int column, const RayHits& ray, int32_t begin,
                                    int32_t count) {
  auto kind_of = [](const PixelHit& hit) {
    if (hit.what == kPixelFloor) return SegmentKind::Floor;
    if (hit.what == kPixelCeiling) return SegmentKind::Ceiling;
    const bool enters = hit.span && (hit.face == Face::X || hit.face == Face::Y);  // Top and Bottom are the other contacts
    return enters ? SegmentKind::Fixed : SegmentKind::Candidates;
  };
  int group = first;  // the first row of the rows found alike so far
  PixelHit group_hit;
  SegmentKind group_kind = SegmentKind::Candidates;
  auto close_group = [&](int end_row) {
    if (group_kind == SegmentKind::Fixed)
      add_fixed(group, end_row, run, column, group_hit);
    else
      segments_.push_back({end_row, group_kind, false, group_kind == SegmentKind::Candidates ? begin : 0,
                           group_kind == SegmentKind::Candidates ? count : 0, {}, {}});
  };
  for (int row = first; row <= last; ++row) {
    const PixelHit hit = candidates_hit(ray, candidates_.data() + begin, count, frame_.eye, slope_at(row, column), frame_.wall_h);
    const SegmentKind kind = kind_of(hit);
    if (row > first && (kind != group_kind || (kind == SegmentKind::Fixed && hit.span != group_hit.span))) {
      close_group(row - 1);
      group = row;
    }
    if (row == group) group_hit = hit, group_kind = kind;
  }
  close_group(last);
}

// Rows [first, last] of `column` whose every pixel meets `hit`.
void ColumnSegments::add_fixed(int first, int last, const ColumnRun& run, int column, const PixelHit& hit) {
  // Down a level column every pixel's depth is s × the same 1/|horizontal part|.
  const bool same_depth = run.level && hit.what != kPixelNothing;
  const PixelDepth depth = same_depth ? PixelDepth(hit.s * frame_.inv_horizontal[static_cast<size_t>(first) * frame_.width + column],
                                                   frame_.min_depth, frame_.max_depth)
                                      : PixelDepth();
  segments_.push_back({last, SegmentKind::Fixed, same_depth, 0, 0, hit, depth});
}

// Rows where every pixel meets `span_hit` unless the floor or the ceiling comes first: as
// floor_or_ceiling with hit.s fixed, the ceiling above (m > 0 and (wall_h − eye)/m < s) and
// the floor below (m < 0 and eye/−m in (0, s)), each a threshold in m.
void ColumnSegments::add_resolved(int first, int last, const ColumnRun& run, int column, const PixelHit& span_hit) {
  const float s = span_hit.s, eye = frame_.eye, wall_h = frame_.wall_h;
  const int below_ceiling = first_where(first, last, column, [&](float m) { return !(m > 0 && (wall_h - eye) / m < s); });
  const int floor_from = first_where(first, last, column, [&](float m) {
    if (!(m < 0)) return false;
    const float sf = eye / -m;
    return sf > 0 && sf < s;
  });
  if (below_ceiling > first) segments_.push_back({below_ceiling - 1, SegmentKind::Ceiling, false, 0, 0, {}, {}});
  if (floor_from > below_ceiling) add_fixed(below_ceiling, floor_from - 1, run, column, span_hit);
  if (last >= floor_from) segments_.push_back({last, SegmentKind::Floor, false, 0, 0, {}, {}});
}

}  // namespace fsnav::sim_bridge::raycast
