#include "fsnav/reactive_base/mask.hpp"

#include <algorithm>
#include <cstring>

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
// Sixteen flags, ANDed at once (a GNU vector: SSE2 on x86-64, NEON on aarch64).
typedef uint8_t Flags16 __attribute__((vector_size(16)));
constexpr size_t kSlack = sizeof(Flags16) - 1;  // and_of_rows reads this far past a row

// out[k] = the AND of count byte rows first[k], first[k + step], first[k + 2·step], ... for k
// below width. The flags are 0 or 1, so their AND is their minimum; it is taken sixteen bytes
// at a time, so every row read must have kSlack readable bytes past `width`.
void and_of_rows(const uint8_t* first, size_t step, int count, int width, uint8_t* out) {
  const auto and_of = [&](int k) {
    Flags16 all = ~Flags16{};
    for (int s = 0; s < count; ++s) {
      Flags16 flags;
      std::memcpy(&flags, first + static_cast<size_t>(s) * step + k, sizeof flags);
      all &= flags;
    }
    return all;
  };
  int k = 0;
  for (; k + static_cast<int>(sizeof(Flags16)) <= width; k += sizeof(Flags16)) {
    const Flags16 all = and_of(k);
    std::memcpy(out + k, &all, sizeof all);
  }
  if (k < width) {
    const Flags16 all = and_of(k);
    std::memcpy(out + k, &all, static_cast<size_t>(width - k));
  }
}
}  // namespace

std::vector<uint8_t> erode_mask(const std::vector<uint8_t>& inside, int width, int height, int px) {
  if (px <= 0) return inside;
  // Separable: along the rows, then down the columns. A pixel stays when every flag of its
  // window of 2 px + 1 (clipped to the box) is 1: the AND of the window's flags. Along a row the
  // windows are shifts of the row padded with px ones at both ends (the box's border does not
  // erode); down the columns they are the rows around it, clipped to the box.
  const size_t area = static_cast<size_t>(width) * height;
  std::vector<uint8_t> padded(static_cast<size_t>(width) + 2 * static_cast<size_t>(px) + kSlack, 1);
  std::vector<uint8_t> rows(area + kSlack), out(area);
  for (int r = 0; r < height; ++r) {
    std::memcpy(padded.data() + px, inside.data() + static_cast<size_t>(r) * width, static_cast<size_t>(width));
    and_of_rows(padded.data(), 1, 2 * px + 1, width, rows.data() + static_cast<size_t>(r) * width);
  }
  for (int r = 0; r < height; ++r) {
    const int top = std::max(0, r - px), bottom = std::min(height - 1, r + px);
    and_of_rows(rows.data() + static_cast<size_t>(top) * width, static_cast<size_t>(width), bottom - top + 1, width,
                out.data() + static_cast<size_t>(r) * width);
  }
  return out;
}

uint64_t count_inside(const std::vector<uint8_t>& flags) {
  // Eight flags (bytes of 0 or 1) at a time: the multiplication sums a word's bytes into its top
  // byte (at most 8, no carry out).
  uint64_t inside = 0;
  size_t i = 0;
  for (; i + 8 <= flags.size(); i += 8) {
    uint64_t word = 0;
    std::memcpy(&word, flags.data() + i, sizeof word);
    inside += (word * 0x0101010101010101ull) >> 56;
  }
  for (; i < flags.size(); ++i) inside += flags[i];
  return inside;
}

}  // namespace fsnav::reactive_base
