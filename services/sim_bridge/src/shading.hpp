#pragma once
// The renderer's shading: renderer.cpp casts the rays and finds what each pixel shows; these
// give it its colour (surface textures, stair treads, fog, in blocks that vectorize). Private
// to the sim.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/building/categories.hpp"

namespace fsnav::sim_bridge::shading {

constexpr building::Rgb kWallColour{205, 200, 190}, kCeilingColour{232, 232, 228}, kVoidColour{20, 20, 24};

inline uint32_t hash2(int32_t a, int32_t b) {
  uint32_t h = static_cast<uint32_t>(a) * 0x8da6b343u ^ static_cast<uint32_t>(b) * 0xd8163841u;
  h ^= h >> 13;
  h *= 0x85ebca6bu;
  return h ^ (h >> 16);
}

// std::floor to an integer without the library call (x within int32, as texture cells are).
inline int32_t floor_to_int(double x) {
  const int32_t i = static_cast<int32_t>(x);
  return i - (x < i ? 1 : 0);
}

// A little texture: ±12 % of brightness from 2 cm cells of the surface.
inline int32_t texture_cell(double u) { return floor_to_int(u * 50); }
// floor_to_int written as a select, so that the blocks' loops vectorize.
[[gnu::always_inline]] inline int32_t floor_to_int_select(double x) {
  const int32_t t = static_cast<int32_t>(x);
  return x < static_cast<double>(t) ? t - 1 : t;
}
inline float brightness(uint32_t h) { return 0.88f + 0.24f * static_cast<float>(h & 0xff) / 255.0f; }
inline float texture(double u, double v) { return brightness(hash2(texture_cell(u), texture_cell(v))); }

// Stairs are carpeted rust red (a fixed colour, outside the hashed category/room palettes).
constexpr building::Rgb kStairColour{168, 64, 40};

// Colour channel × shade to a byte. Every shade is a product of positive factors (the fog is
// at least 0.52), so only the upper clamp can apply; written as a select it is one min
// instruction (std::clamp compiles to branches here).
inline uint8_t to_byte(float v) { return static_cast<uint8_t>(static_cast<int>(v < 255.0f ? v : 255.0f)); }

// std::fmod(x, period) < threshold for x ≥ 0 (the library fmod costs a call per floor pixel).
// With the right quotient the remainder below is within x·2⁻⁵³ of fmod's exact one, and a
// quotient one off puts it outside [0, period); so it decides unless it lies within the
// margin of 0, the threshold or the period, where fmod itself decides: the same outcome.
inline bool remainder_below(double x, double period, double threshold) {
  const double r = x - static_cast<double>(static_cast<int64_t>(x / period)) * period;
  const double margin = 1e-12 * (1.0 + x);
  if (r > margin && r < threshold - margin) return true;
  if (r > threshold + margin && r < period - margin) return false;
  return std::fmod(x, period) < threshold;
}

// Treads 0.25 m deep with a dark nosing on the sloped surface; the side faces darker. What
// a stair's shading needs of the building, taken once per frame: Stair::along, lateral and
// length each take a hypot and Building::floor a search, which per stair pixel added up.
// The same expressions as those, so the same values.
struct StairShading {
  double bottom_x, bottom_y;
  double axis_x, axis_y;  // top − bottom
  double length, length_sq;
  double z0, z1;  // elevations of the lower and upper floors

  StairShading(const building::Building& building, const building::Stair& stair);
  // The shade at (x, y, z), z relative to the floor at `floor_elevation_m`.
  float shade(double floor_elevation_m, double x, double y, double z) const;
};

// A pixel's colour is base · shade · texture(u, v) · fog (texture 1 when not textured), in
// that order of float products. The first pass over a row finds what each pixel shows and
// fills these (one array per field); the second computes the colours with no branch on the
// kind of surface, in blocks of kShadeBlock pixels: loops of a fixed count over arrays, which
// the compiler turns into vector instructions (GCC at -O2 only vectorizes loops that need no
// scalar remainder). Lane by lane these are the same IEEE operations, so the same bytes.
constexpr int kShadeBlock = 16;

struct RowSurfaces {
  std::vector<double> u, v;
  std::vector<float> shade, fog;
  std::vector<float> red, green, blue;  // the base colour, one array per channel (rgb_words)
  std::vector<int32_t> textured;        // 1 or 0

  void resize(int width) {
    const size_t n = static_cast<size_t>((width + kShadeBlock - 1) / kShadeBlock * kShadeBlock);
    for (auto* f : {&u, &v}) f->assign(n, 0.0);
    for (auto* f : {&shade, &fog}) f->assign(n, 1.0f);
    for (auto* f : {&red, &green, &blue}) f->assign(n, 0.0f);
    textured.assign(n, 0);
  }

  // Writes one pixel's fields through raw pointers, taken once per frame: through the
  // vectors the compiler would reload every data pointer after a store that may alias it
  // (the colour was stored as bytes, which may alias anything), for every pixel.
  struct Writer {
    double *u, *v;
    float *shade, *fog;
    float *red, *green, *blue;
    int32_t* textured;
    void set(int i, double tu, double tv, float s, float f, building::Rgb colour, bool with_texture) const {
      const size_t k = static_cast<size_t>(i);
      u[k] = tu, v[k] = tv, shade[k] = s, fog[k] = f, textured[k] = with_texture ? 1 : 0;
      red[k] = colour.r, green[k] = colour.g, blue[k] = colour.b;
    }
  };
  Writer writer() { return {u.data(), v.data(), shade.data(), fog.data(), red.data(), green.data(), blue.data(), textured.data()}; }
};

// Colours of the pixels [start, start + count) of a row, count ≤ kShadeBlock, into `out`.
void shade_block(const RowSurfaces& row, size_t start, int count, uint8_t* out);

// On x86-64 the blocks are also built for AVX2 and AVX-512F (the best the CPU has is chosen
// at load time): two and four times the lanes, and the hash's 32-bit products in one
// instruction each. The same IEEE operations lane by lane (AVX-512F brings fused
// multiply-add, but the files with blocks are built with -ffp-contract=off: CMakeLists.txt),
// so the same bytes; test_renderer_identity runs whichever clone its machine picks.
// These names are no targets elsewhere (aarch64: a compile error).
#if defined(__x86_64__)
#define FSNAV_SHADE_BLOCK_CLONES [[gnu::target_clones("avx512f", "avx2", "default")]]
#else
#define FSNAV_SHADE_BLOCK_CLONES
#endif

// The bytes of a block's pixels, base colour × factor (each channel held as a float: its byte
// as to_byte's product would convert it, exactly): each pixel's three in the low bytes of a
// word (vector lanes too), for store_rgb_words. to_byte, without the narrowing to 8 bits that
// its value in [0, 255] does not need (32-bit lanes throughout, no byte unpacking).
[[gnu::always_inline]] inline void rgb_words(const float* red, const float* green, const float* blue, const float* factor,
                                             uint32_t* rgb) {
  auto byte = [](float v) { return static_cast<uint32_t>(static_cast<int32_t>(v < 255.0f ? v : 255.0f)); };
  for (int i = 0; i < kShadeBlock; ++i)
    rgb[i] = byte(red[i] * factor[i]) | byte(green[i] * factor[i]) << 8 | byte(blue[i] * factor[i]) << 16;
}

// One 4-byte store per pixel: its fourth byte, 0, is overwritten by the next pixel's store,
// and the last pixel stores only its three.
[[gnu::always_inline]] inline void store_rgb_words(const uint32_t* rgb, int count, uint8_t* out) {
  static_assert(std::endian::native == std::endian::little, "the word's low byte is the first in memory");
  for (int i = 0; i + 1 < count; ++i) std::memcpy(out + 3 * i, &rgb[i], 4);
  std::memcpy(out + 3 * (count - 1), &rgb[count - 1], 3);
}

}  // namespace fsnav::sim_bridge::shading
