#pragma once
// The segmenter's mask of a detection, run-length encoded over its box (ObjectDetection.mask_runs in
// idl/fsnav.idl): runs walk the box row-major and alternate outside, inside, outside, ...,
// starting outside; only the first may be 0; they sum to the box's area.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fsnav::reactive_base {

inline constexpr size_t kMaxMaskRuns = 4096;  // the IDL bound of ObjectDetection.mask_runs

// Empty when `runs` is a well-formed mask of a `width` x `height` box; otherwise what is
// wrong with it (too many runs, an empty run after the first, runs that do not cover the box).
std::string validate_mask(std::span<const uint32_t> runs, int width, int height);

// Calls visit(row, x_begin, x_end) for each inside span of each row, in box coordinates
// (0 <= x_begin < x_end <= width), top to bottom. `runs` must be valid for the box.
template <class Visit>
void for_each_mask_span(std::span<const uint32_t> runs, int width, Visit&& visit) {
  uint64_t at = 0;  // pixel index in the box, row-major
  for (size_t i = 0; i < runs.size(); ++i) {
    const uint64_t end = at + runs[i];
    for (uint64_t p = at; i % 2 == 1 && p < end;) {  // odd runs are inside
      const uint64_t row = p / static_cast<uint64_t>(width), row_end = (row + 1) * static_cast<uint64_t>(width);
      const uint64_t span_end = end < row_end ? end : row_end;
      visit(static_cast<int>(row), static_cast<int>(p - row * width), static_cast<int>(span_end - row * width));
      p = span_end;
    }
    at = end;
  }
}

// Number of inside pixels of a valid mask.
uint64_t mask_pixels(std::span<const uint32_t> runs);

// A valid mask as one flag per pixel of its box, row-major.
std::vector<uint8_t> decode_mask(std::span<const uint32_t> runs, int width, int height);

// Erodes `inside` (row-major, `width` x `height`, flags of 0 or 1 as decode_mask makes them)
// by a (2 px + 1)-square: a pixel stays only
// when every pixel within `px` of it (Chebyshev) inside the box is inside. The box's border
// does not erode (as OpenCV's erode with its default border), so an object cut by the image
// edge keeps its edge pixels.
std::vector<uint8_t> erode_mask(const std::vector<uint8_t>& inside, int width, int height, int px);

// How many of `flags` (each 0 or 1, as decode_mask and erode_mask make them) are 1.
uint64_t count_inside(const std::vector<uint8_t>& flags);

}  // namespace fsnav::reactive_base
