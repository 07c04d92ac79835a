#include "fsnav/reactive_base/mask.hpp"

#include <algorithm>

namespace fsnav::reactive_base {

std::string validate_mask(std::span<const uint32_t> runs, int width, int height) {
  if (runs.size() > kMaxMaskRuns) {
    return "mask has " + std::to_string(runs.size()) + " runs, more than the " + std::to_string(kMaxMaskRuns) +
           " allowed";
  }
  uint64_t sum = 0;
  for (size_t i = 0; i < runs.size(); ++i) {
    // A zero run after the first would make the encoding ambiguous (two runs of one kind merged).
    if (runs[i] == 0 && i > 0) return "mask run " + std::to_string(i) + " is empty (only the first run may be 0)";
    sum += runs[i];
  }
  const uint64_t area = static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
  if (sum != area) {
    return "mask runs cover " + std::to_string(sum) + " pixels, the " + std::to_string(width) + "x" +
           std::to_string(height) + " box has " + std::to_string(area);
  }
  return {};
}

uint64_t mask_pixels(std::span<const uint32_t> runs) {
  uint64_t inside = 0;
  for (size_t i = 1; i < runs.size(); i += 2) inside += runs[i];
  return inside;
}

std::vector<uint8_t> decode_mask(std::span<const uint32_t> runs, int width, int height) {
  std::vector<uint8_t> inside(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  for_each_mask_span(runs, width, [&](int row, int x_begin, int x_end) {
    std::fill_n(inside.begin() + static_cast<long>(row) * width + x_begin, x_end - x_begin, 1);
  });
  return inside;
}

std::vector<uint8_t> erode_mask(const std::vector<uint8_t>& inside, int width, int height, int px) {
  if (px <= 0) return inside;
  // Separable: along the rows, then down the columns. Each pass slides a window of 2 px + 1
  // pixels (clipped to the box) and counts the outside pixels in it; a pixel stays when the
  // count is 0. The column pass moves all columns' windows down a row at a time, so both
  // passes read the mask row by row.
  std::vector<uint8_t> rows(inside.size()), out(inside.size());
  for (int r = 0; r < height; ++r) {
    const uint8_t* in = inside.data() + static_cast<size_t>(r) * width;
    uint8_t* eroded = rows.data() + static_cast<size_t>(r) * width;
    int outside = 0;
    for (int k = 0; k < std::min(width, px + 1); ++k) outside += !in[k];
    for (int k = 0; k < width; ++k) {
      eroded[k] = outside == 0;
      if (k + px + 1 < width) outside += !in[k + px + 1];
      if (k - px >= 0) outside -= !in[k - px];
    }
  }
  std::vector<int> outside(static_cast<size_t>(width), 0);
  const auto slide = [&](int r, int delta) {
    const uint8_t* row = rows.data() + static_cast<size_t>(r) * width;
    for (int c = 0; c < width; ++c) outside[static_cast<size_t>(c)] += delta * !row[c];
  };
  for (int r = 0; r < std::min(height, px + 1); ++r) slide(r, +1);
  for (int r = 0; r < height; ++r) {
    uint8_t* eroded = out.data() + static_cast<size_t>(r) * width;
    for (int c = 0; c < width; ++c) eroded[c] = outside[static_cast<size_t>(c)] == 0;
    if (r + px + 1 < height) slide(r + px + 1, +1);
    if (r - px >= 0) slide(r - px, -1);
  }
  return out;
}

}  // namespace fsnav::reactive_base
