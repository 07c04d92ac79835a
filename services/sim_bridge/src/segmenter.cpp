#include "fsnav/sim_bridge/segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "fsnav/sim_bridge/perception.hpp"

namespace fsnav::sim_bridge {

SegmenterParams load_segmenter_params(const Config& s) {
  s.expect_only({"boundary_sd_px", "boundary_sd_fraction", "leak_probability", "leak_max_px", "thin_part_px",
                 "thin_miss_probability"});
  SegmenterParams p;
  p.boundary_sd_px = s.get_double("boundary_sd_px", 0, 50);
  p.boundary_sd_fraction = s.get_double("boundary_sd_fraction", 0, 1);
  p.leak_probability = s.get_double("leak_probability", 0, 1);
  p.leak_max_px = static_cast<int>(s.get_int("leak_max_px", 1, 100));
  p.thin_part_px = static_cast<int>(s.get_int("thin_part_px", 0, 100));
  p.thin_miss_probability = s.get_double("thin_miss_probability", 0, 1);
  return p;
}

std::vector<uint32_t> encode_mask_runs(const std::vector<uint8_t>& inside, int width, int height) {
  std::vector<uint32_t> runs{0};
  uint8_t current = 0;
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t v = inside[i] ? 1 : 0;
    if (v != current) {
      runs.push_back(0);
      current = v;
    }
    ++runs.back();
  }
  return runs;
}

int32_t mask_target(const Frame& frame, const SimDetection& d) {
  if (d.object >= 0) return d.object;
  if (d.stair >= 0) return kPixelStairs - d.stair;
  std::map<int32_t, int> counts;
  for (int y = d.y0; y <= d.y1; ++y)
    for (int x = d.x0; x <= d.x1; ++x) ++counts[frame.instance[static_cast<size_t>(y) * frame.width() + x]];
  return std::max_element(counts.begin(), counts.end(), [](const auto& a, const auto& b) { return a.second < b.second; })
      ->first;
}

namespace {

// The box of a detection as a small grid of the frame's instance ids.
struct BoxGrid {
  int width = 0, height = 0;
  std::vector<int32_t> ids;
  std::vector<uint8_t> mask;
  uint8_t& at(int r, int c) { return mask[static_cast<size_t>(r) * width + c]; }
  int32_t id(int r, int c) const { return ids[static_cast<size_t>(r) * width + c]; }
};

// Clears the runs of `grid` narrower than `min_px`, along rows and along columns (both found
// on the unchanged mask).
void drop_thin_parts(BoxGrid& g, int min_px) {
  std::vector<uint8_t> thin(g.mask.size(), 0);
  auto scan = [&](int lines, int length, auto&& index) {
    for (int l = 0; l < lines; ++l) {
      for (int i = 0; i < length;) {
        if (!g.mask[index(l, i)]) {
          ++i;
          continue;
        }
        int end = i;
        while (end < length && g.mask[index(l, end)]) ++end;
        if (end - i < min_px)
          for (int k = i; k < end; ++k) thin[index(l, k)] = 1;
        i = end;
      }
    }
  };
  scan(g.height, g.width, [&](int r, int c) { return static_cast<size_t>(r) * g.width + c; });
  scan(g.width, g.height, [&](int c, int r) { return static_cast<size_t>(r) * g.width + c; });
  for (size_t i = 0; i < thin.size(); ++i)
    if (thin[i]) g.mask[i] = 0;
}

// Grows the mask `depth` pixels (4-neighbour steps) into pixels of other objects.
void leak_into_neighbours(BoxGrid& g, int32_t target, int depth) {
  for (int step = 0; step < depth; ++step) {
    std::vector<size_t> grown;
    for (int r = 0; r < g.height; ++r)
      for (int c = 0; c < g.width; ++c) {
        const int32_t id = g.id(r, c);
        if (g.at(r, c) || id < 0 || id == target) continue;
        const bool touches = (r > 0 && g.at(r - 1, c)) || (r + 1 < g.height && g.at(r + 1, c)) ||
                             (c > 0 && g.at(r, c - 1)) || (c + 1 < g.width && g.at(r, c + 1));
        if (touches) grown.push_back(static_cast<size_t>(r) * g.width + c);
      }
    if (grown.empty()) return;
    for (size_t i : grown) g.mask[i] = 1;
  }
}

// Moves the mask's top and bottom rows by `top` and `bottom` px (positive: inward).
void move_top_and_bottom(BoxGrid& g, int top, int bottom) {
  int first = -1, last = -1;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c)
      if (g.at(r, c)) {
        if (first < 0) first = r;
        last = r;
        break;
      }
  if (first < 0) return;
  auto copy_row = [&](int from, int to) {
    std::copy_n(g.mask.begin() + static_cast<long>(from) * g.width, g.width, g.mask.begin() + static_cast<long>(to) * g.width);
  };
  auto clear_row = [&](int r) { std::fill_n(g.mask.begin() + static_cast<long>(r) * g.width, g.width, 0); };
  for (int k = 0; k < top && first + k <= last; ++k) clear_row(first + k);
  for (int k = 1; k <= -top && first - k >= 0; ++k) copy_row(first, first - k);
  for (int k = 0; k < bottom && last - k >= first + std::max(0, top); ++k) clear_row(last - k);
  for (int k = 1; k <= -bottom && last + k < g.height; ++k) copy_row(last, last + k);
}

// Moves both ends of every run of every row by N(0, sd) px (positive: inward), within the box.
void jitter_row_edges(BoxGrid& g, double sd, Rng& rng) {
  std::vector<uint8_t> row(static_cast<size_t>(g.width));
  for (int r = 0; r < g.height; ++r) {
    std::fill(row.begin(), row.end(), 0);
    for (int c = 0; c < g.width;) {
      if (!g.at(r, c)) {
        ++c;
        continue;
      }
      int end = c;
      while (end < g.width && g.at(r, end)) ++end;
      const int begin = std::clamp(c + static_cast<int>(std::lround(rng.normal(0, sd))), 0, g.width);
      const int finish = std::clamp(end - static_cast<int>(std::lround(rng.normal(0, sd))), 0, g.width);
      for (int k = begin; k < finish; ++k) row[static_cast<size_t>(k)] = 1;
      c = end;
    }
    std::copy(row.begin(), row.end(), g.mask.begin() + static_cast<long>(r) * g.width);
  }
}

}  // namespace

std::vector<uint32_t> Segmenter::segment(const Frame& frame, const SimDetection& d, Rng& rng) const {
  const SegmenterParams& p = params_;
  const double u_thin = rng.uniform(), u_leak = rng.uniform();
  const int leak_depth = 1 + static_cast<int>(rng.below(static_cast<uint64_t>(p.leak_max_px)));
  BoxGrid g;
  g.width = d.x1 - d.x0 + 1;
  g.height = d.y1 - d.y0 + 1;
  const int32_t target = mask_target(frame, d);
  g.ids.resize(static_cast<size_t>(g.width) * g.height);
  g.mask.resize(g.ids.size());
  size_t pixels = 0;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const int32_t id = frame.instance[static_cast<size_t>(d.y0 + r) * frame.width() + d.x0 + c];
      g.ids[static_cast<size_t>(r) * g.width + c] = id;
      g.at(r, c) = id == target;
      pixels += id == target;
    }
  const double sd = p.boundary_sd_px + p.boundary_sd_fraction * std::sqrt(static_cast<double>(pixels));
  const int top = static_cast<int>(std::lround(rng.normal(0, sd)));
  const int bottom = static_cast<int>(std::lround(rng.normal(0, sd)));
  if (u_thin < p.thin_miss_probability && p.thin_part_px > 1) drop_thin_parts(g, p.thin_part_px);
  if (u_leak < p.leak_probability) leak_into_neighbours(g, target, leak_depth);
  move_top_and_bottom(g, top, bottom);
  jitter_row_edges(g, sd, rng);
  std::vector<uint32_t> runs = encode_mask_runs(g.mask, g.width, g.height);
  if (runs.size() > kMaxMaskRuns) return {};
  return runs;
}

}  // namespace fsnav::sim_bridge
