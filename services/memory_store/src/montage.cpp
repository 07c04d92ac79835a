#include "fsnav/memory_store/montage.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace fsnav::memory_store {

namespace {

constexpr int kMaxColumns = 4;
constexpr int kGlyphWidth = 3;
constexpr int kGlyphHeight = 5;
constexpr int kGlyphScale = 3;  // font pixel -> image pixels; a digit is 9×15 px on a 160×120 tile

// 3×5 bitmaps of the digits, one row per entry, bit 2 = leftmost column. A hand-made font
// keeps the labels independent of OpenCV's text rendering (OpenCV stays in common/image.cpp).
constexpr std::array<std::array<uint8_t, kGlyphHeight>, 10> kDigits{{
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7},
}};

void fill_rect(Image& image, int x0, int y0, int w, int h, uint8_t value) {
  for (int r = std::max(0, y0); r < std::min(image.height, y0 + h); ++r) {
    for (int c = std::max(0, x0); c < std::min(image.width, x0 + w); ++c) {
      uint8_t* px = image.at(r, c);
      for (int ch = 0; ch < image.channels; ++ch) px[ch] = value;
    }
  }
}

// White digits on a black box at (x0, y0).
void draw_label(Image& image, int x0, int y0, int number) {
  const std::string text = std::to_string(number);
  const int advance = (kGlyphWidth + 1) * kGlyphScale;
  const int margin = kGlyphScale;
  fill_rect(image, x0, y0, static_cast<int>(text.size()) * advance + margin, kGlyphHeight * kGlyphScale + 2 * margin,
            0);
  for (size_t i = 0; i < text.size(); ++i) {
    const auto& glyph = kDigits[static_cast<size_t>(text[i] - '0')];
    const int gx = x0 + margin + static_cast<int>(i) * advance;
    for (int row = 0; row < kGlyphHeight; ++row) {
      for (int col = 0; col < kGlyphWidth; ++col) {
        if (glyph[row] & (4 >> col)) {
          fill_rect(image, gx + col * kGlyphScale, y0 + margin + row * kGlyphScale, kGlyphScale, kGlyphScale, 255);
        }
      }
    }
  }
}

Image as_rgb(const Image& tile) {
  if (tile.channels == 3) return tile;
  Image rgb = make_image(tile.width, tile.height, 3);
  for (int r = 0; r < tile.height; ++r) {
    for (int c = 0; c < tile.width; ++c) {
      const uint8_t grey = tile.at(r, c)[0];
      uint8_t* px = rgb.at(r, c);
      px[0] = px[1] = px[2] = grey;
    }
  }
  return rgb;
}

}  // namespace

MontageLayout montage_layout(size_t tiles) {
  if (tiles == 0) return {};
  const int columns = static_cast<int>(std::min<size_t>(tiles, kMaxColumns));
  return MontageLayout{columns, static_cast<int>((tiles + columns - 1) / columns)};
}

std::vector<size_t> uniform_subsample(size_t available, size_t chosen) {
  std::vector<size_t> out;
  chosen = std::min(chosen, available);
  for (size_t i = 0; i < chosen; ++i) out.push_back((2 * i + 1) * available / (2 * chosen));
  return out;
}

Image compose_montage(const std::vector<Image>& tiles, const MontageSettings& settings) {
  const MontageLayout layout = montage_layout(tiles.size());
  Image montage = make_image(layout.columns * settings.tile_width, layout.rows * settings.tile_height, 3);
  for (size_t i = 0; i < tiles.size(); ++i) {
    const Image tile = as_rgb(resize(tiles[i], settings.tile_width, settings.tile_height));
    const int x0 = static_cast<int>(i) % layout.columns * settings.tile_width;
    const int y0 = static_cast<int>(i) / layout.columns * settings.tile_height;
    for (int r = 0; r < tile.height; ++r) {
      std::copy_n(tile.at(r, 0), static_cast<size_t>(tile.width) * 3, montage.at(y0 + r, x0));
    }
    draw_label(montage, x0, y0, static_cast<int>(i) + 1);
  }
  return montage;
}

}  // namespace fsnav::memory_store
