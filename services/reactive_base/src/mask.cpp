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

namespace {
// One pass of a separable erosion, over each of `lines` lines of `length` pixels: a pixel stays
// when every pixel of its line within `px` of it is inside (a prefix count of outside pixels
// answers that per pixel). `at(line, k)` is the index of the k-th pixel of a line.
template <class Index>
void erode_lines(const std::vector<uint8_t>& in, std::vector<uint8_t>& out, int lines, int length, int px, Index&& at) {
  std::vector<int> outside_before(static_cast<size_t>(length) + 1);
  for (int l = 0; l < lines; ++l) {
    for (int k = 0; k < length; ++k) outside_before[static_cast<size_t>(k) + 1] = outside_before[static_cast<size_t>(k)] + !in[at(l, k)];
    for (int k = 0; k < length; ++k) {
      const int lo = std::max(0, k - px), hi = std::min(length, k + px + 1);
      out[at(l, k)] = outside_before[static_cast<size_t>(hi)] == outside_before[static_cast<size_t>(lo)];
    }
  }
}
}  // namespace

std::vector<uint8_t> erode_mask(const std::vector<uint8_t>& inside, int width, int height, int px) {
  if (px <= 0) return inside;
  std::vector<uint8_t> rows(inside.size()), out(inside.size());
  erode_lines(inside, rows, height, width, px, [&](int r, int c) { return static_cast<size_t>(r) * width + c; });
  erode_lines(rows, out, width, height, px, [&](int c, int r) { return static_cast<size_t>(r) * width + c; });
  return out;
}

}  // namespace fsnav::reactive_base
