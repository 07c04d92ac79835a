// jpeg_thumbnail is encode_jpeg(resize(decode_image(...))) byte for byte: colour (with fine
// detail, where a channel swap or another interpolation would show), grey, and PNG with alpha;
// a malformed buffer gives decode_image's error.
#include <gtest/gtest.h>

#include <cstdint>

#include "fsnav/common/image.hpp"

namespace fsnav {
namespace {

Image pattern(int width, int height, int channels) {
  Image image = make_image(width, height, channels);
  uint32_t state = 7;
  for (uint8_t& p : image.pixels) {
    state = state * 1664525u + 1013904223u;
    p = static_cast<uint8_t>(state >> 24);
  }
  for (int r = 0; r < height; ++r)  // a smooth part too: most of a rendered frame
    for (int c = 0; c < width / 2; ++c)
      for (int k = 0; k < channels; ++k) image.at(r, c)[k] = static_cast<uint8_t>((r * (k + 1) + c * (3 - k)) & 255);
  return image;
}

void expect_same_thumbnail(const std::vector<uint8_t>& encoded, int width, int height) {
  const auto decoded = decode_image(encoded);
  ASSERT_TRUE(decoded);
  const std::vector<uint8_t> before = encode_jpeg(resize(decoded.value(), width, height));
  const auto now = jpeg_thumbnail(encoded.data(), encoded.size(), width, height);
  ASSERT_TRUE(now);
  EXPECT_EQ(now.value(), before);
}

TEST(JpegThumbnail, SameBytesAsDecodeResizeEncode) {
  expect_same_thumbnail(encode_jpeg(pattern(640, 480, 3)), 160, 120);
  expect_same_thumbnail(encode_jpeg(pattern(640, 480, 3), 95), 120, 90);  // not a whole factor
  expect_same_thumbnail(encode_jpeg(pattern(320, 240, 1)), 160, 120);
  expect_same_thumbnail(encode_png(pattern(64, 48, 4)), 16, 12);
}

TEST(JpegThumbnail, MalformedBufferGivesDecodeImagesError) {
  const std::vector<uint8_t> junk{1, 2, 3, 4, 5};
  const auto now = jpeg_thumbnail(junk.data(), junk.size(), 16, 12);
  ASSERT_FALSE(now);
  EXPECT_EQ(now.error(), decode_image(junk).error());
  EXPECT_EQ(jpeg_thumbnail(nullptr, 0, 16, 12).error(), "empty image buffer");
}

}  // namespace
}  // namespace fsnav
