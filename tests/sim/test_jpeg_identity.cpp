// The JPEG bytes of the TurboJPEG encoder (common/jpeg_encoder.hpp) against OpenCV's
// cv::imencode, the encoder it replaced, on what the stack encodes: the sim's rendered
// frames (quality 80, config/sim_bridge.yaml), the base's keyframe thumbnails and gate crops
// (odd sizes, quality 85), and grey images. Same bytes, so no decoder sees anything change
// (the sim VLM backend seeds its answers without the images' bytes since session 17).
//
// And the pixels of the TurboJPEG decoder (common/jpeg_decoder.hpp) against decode_image
// (OpenCV's cv::imdecode, then BGR→RGB), the decoder it replaced in the reactive base, on what
// the base decodes (the sim's frames, its own thumbnails and crops); what it hands on to
// decode_image (PNG, damaged JPEG, junk); its reused buffer; and the keyframe thumbnail as the
// base made it before (imdecode, INTER_AREA resize and imencode, all in OpenCV's BGR).
// And the DCT-scaled decode the base's thumbnails come from since session 17: its size, and
// pixels within a few levels of the whole decode's INTER_AREA resize.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/common/jpeg_decoder.hpp"
#include "fsnav/common/jpeg_encoder.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/renderer.hpp"

namespace fsnav::sim_bridge {
namespace {

// encode_jpeg as it was: RGB to OpenCV's BGR, then imencode.
std::vector<uint8_t> opencv_jpeg(const Image& image, int quality) {
  cv::Mat mat(image.height, image.width, CV_8UC(image.channels), const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  if (image.channels == 3)
    cv::cvtColor(mat, bgr, cv::COLOR_RGB2BGR);
  else
    bgr = mat;
  std::vector<uint8_t> out;
  cv::imencode(".jpg", bgr, out, {cv::IMWRITE_JPEG_QUALITY, quality});
  return out;
}

std::vector<uint8_t> bytes_of(std::span<const uint8_t> s) { return {s.begin(), s.end()}; }

std::vector<uint8_t> turbo_jpeg(const Image& image, int quality) {
  JpegEncoder encoder;
  return bytes_of(encoder.encode(image, quality));
}

// Rendered frames of sampled starts, level (as the stack's camera) and tilted.
std::vector<Image> rendered_frames(int width, int height) {
  const building::Building b = generate_building({.name = "jpeg", .seed = 29, .width_m = 14, .depth_m = 10, .clutter_per_room_max = 4});
  CameraParams camera;
  camera.width = width, camera.height = height;
  Renderer renderer(b, camera);
  std::vector<Image> out;
  for (const auto& e : sample_episodes(b, {"chair", "bed", "sofa", "toilet"}, 5, 3))
    for (double tilt : {0.0, -0.52}) {
      AgentState a;
      a.floor = e.floor, a.x = e.start_x, a.y = e.start_y, a.yaw = e.start_yaw, a.tilt = tilt;
      out.push_back(renderer.render(a).rgb);
    }
  return out;
}

TEST(JpegIdentity, RenderedFramesGiveOpenCvsBytes) {
  JpegEncoder encoder;  // one encoder for all frames, as the sim keeps one
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
    const std::vector<Image> frames = rendered_frames(w, h);
    ASSERT_EQ(frames.size(), 10u);
    for (const Image& f : frames) {
      for (int quality : {80, 85}) {
        const std::vector<uint8_t> expected = opencv_jpeg(f, quality);
        ASSERT_GT(expected.size(), 1000u);
        EXPECT_EQ(bytes_of(encoder.encode(f, quality)), expected) << w << "x" << h << " quality " << quality;
        EXPECT_EQ(encode_jpeg(f, quality), expected);
      }
    }
  }
}

// What the base encodes from a decoded frame: thumbnails (resized) and crops of any size,
// odd widths and heights included (partial MCUs of the 4:2:0 blocks).
TEST(JpegIdentity, ThumbnailsCropsAndGreyGiveOpenCvsBytes) {
  const std::vector<Image> frames = rendered_frames(640, 480);
  JpegEncoder encoder;
  for (const Image& f : {resize(frames[0], 160, 120), crop(frames[1], 101, 57, 138, 80), crop(frames[2], 0, 0, 1, 1),
                         crop(frames[3], 300, 200, 417, 391)}) {
    EXPECT_EQ(bytes_of(encoder.encode(f, 85)), opencv_jpeg(f, 85)) << f.width << "x" << f.height;
  }
  Image grey = make_image(77, 45, 1);
  for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = static_cast<uint8_t>((i * 37) ^ (i >> 3));
  EXPECT_EQ(bytes_of(encoder.encode(grey, 80)), opencv_jpeg(grey, 80));
}

TEST(JpegIdentity, DecodesToTheSamePixelsAsBefore) {
  const Image f = rendered_frames(320, 240)[0];
  JpegEncoder encoder;
  const auto decoded = decode_image(bytes_of(encoder.encode(f, 80)));
  const auto before = decode_image(opencv_jpeg(f, 80));
  ASSERT_TRUE(decoded && before);
  EXPECT_EQ(decoded->pixels, before->pixels);
}

// Malformed input: a clear error, and the encoder still works afterwards.
TEST(JpegIdentity, RejectsWhatItCannotEncode) {
  JpegEncoder encoder;
  EXPECT_THROW(encoder.encode(Image{}, 80), std::invalid_argument);
  EXPECT_THROW(encoder.encode(make_image(8, 8, 4), 80), std::invalid_argument);
  EXPECT_THROW(encoder.encode(make_image(8, 8, 2), 80), std::invalid_argument);
  EXPECT_THROW(encoder.encode(make_image(8, 8, 3), 0), std::invalid_argument);
  EXPECT_THROW(encoder.encode(make_image(8, 8, 3), 101), std::invalid_argument);
  try {
    encoder.encode(make_image(8, 8, 4), 80);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4 channels"), std::string::npos) << e.what();
  }
  const Image ok = make_image(16, 16, 3);
  EXPECT_EQ(bytes_of(encoder.encode(ok, 80)), opencv_jpeg(ok, 80));
}

void expect_same_pixels(JpegDecoder& decoder, const std::vector<uint8_t>& file, Image& into, const char* what) {
  const auto before = decode_image(file);
  ASSERT_TRUE(before) << what;
  ASSERT_EQ(decoder.decode(file.data(), file.size(), into), std::nullopt) << what;
  EXPECT_EQ(into.width, before->width) << what;
  EXPECT_EQ(into.height, before->height) << what;
  EXPECT_EQ(into.channels, before->channels) << what;
  EXPECT_TRUE(into.pixels == before->pixels) << what << " " << before->width << "x" << before->height;
}

TEST(JpegDecoderIdentity, SimFramesThumbnailsAndCropsGiveDecodeImagesPixels) {
  JpegDecoder decoder;
  Image into;  // one buffer for all, as the base keeps one: large, then small, then large again
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
    const std::vector<Image> frames = rendered_frames(w, h);
    ASSERT_EQ(frames.size(), 10u);
    for (const Image& f : frames) {
      expect_same_pixels(decoder, turbo_jpeg(f, 80), into, "frame");
      expect_same_pixels(decoder, turbo_jpeg(resize(f, 160, 120), 85), into, "thumbnail");
      expect_same_pixels(decoder, turbo_jpeg(crop(f, 101, 57, 138, 80), 85), into, "odd crop");
      expect_same_pixels(decoder, turbo_jpeg(crop(f, 0, 0, 1, 1), 85), into, "1x1 crop");
    }
  }
  Image grey = make_image(77, 45, 1);
  for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = static_cast<uint8_t>((i * 37) ^ (i >> 3));
  expect_same_pixels(decoder, turbo_jpeg(grey, 80), into, "grey");
}

// OpenCV's own encodings: quality 100, progressive, restart markers (TurboJPEG decodes them
// itself), and
// what goes to decode_image: PNG, with alpha too.
TEST(JpegDecoderIdentity, OtherEncodingsGiveDecodeImagesPixels) {
  const Image f = rendered_frames(320, 240)[3];
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.pixels.data())), bgr, cv::COLOR_RGB2BGR);
  cv::Mat bgra;
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  const auto encoded = [](const char* ext, const cv::Mat& m, const std::vector<int>& params) {
    std::vector<uint8_t> out;
    cv::imencode(ext, m, out, params);
    return out;
  };
  JpegDecoder decoder;
  Image into;
  expect_same_pixels(decoder, encoded(".jpg", bgr, {cv::IMWRITE_JPEG_QUALITY, 100}), into, "quality 100");
  expect_same_pixels(decoder, encoded(".jpg", bgr, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}), into, "progressive");
  expect_same_pixels(decoder, encoded(".jpg", bgr, {cv::IMWRITE_JPEG_RST_INTERVAL, 3}), into, "restart markers");
  expect_same_pixels(decoder, encoded(".png", bgr, {}), into, "png");
  expect_same_pixels(decoder, encoded(".png", bgra, {}), into, "png with alpha");
}

// A damaged file: TurboJPEG stops at libjpeg's first warning and decode_image answers, so the
// result is OpenCV's (which pads a truncated file), and junk gets decode_image's error.
TEST(JpegDecoderIdentity, DamagedFilesGetDecodeImagesAnswer) {
  const std::vector<uint8_t> file = turbo_jpeg(rendered_frames(320, 240)[1], 80);
  JpegDecoder decoder;
  Image into;
  std::vector<uint8_t> truncated(file.begin(), file.begin() + static_cast<long>(file.size() * 2 / 3));
  const auto before = decode_image(truncated);
  if (before) {
    ASSERT_EQ(decoder.decode(truncated.data(), truncated.size(), into), std::nullopt);
    EXPECT_TRUE(into.pixels == before->pixels);
  } else {
    EXPECT_EQ(decoder.decode(truncated.data(), truncated.size(), into), before.error());
  }
  const std::vector<uint8_t> junk{0xFF, 0xD8, 0xFF, 0x00, 1, 2, 3, 4};
  ASSERT_FALSE(decode_image(junk));
  EXPECT_EQ(decoder.decode(junk.data(), junk.size(), into), decode_image(junk).error());
  EXPECT_EQ(decoder.decode(nullptr, 0, into), std::string("empty image buffer"));
  expect_same_pixels(decoder, file, into, "after the damaged ones");
}

// The keyframe thumbnail as the base made it before this decoder (jpeg_thumbnail: the frame
// decoded and shrunk in BGR, OpenCV's imencode) against what it makes now (decoded here into
// RGB, resize, the TurboJPEG encoder): the same bytes.
TEST(JpegDecoderIdentity, KeyframeThumbnailsKeepTheirBytes) {
  JpegDecoder decoder;
  Image into;
  JpegEncoder encoder;
  for (const Image& f : rendered_frames(640, 480)) {
    const std::vector<uint8_t> file = turbo_jpeg(f, 80);
    cv::Mat small;
    cv::resize(cv::imdecode(cv::Mat(1, static_cast<int>(file.size()), CV_8UC1, const_cast<uint8_t*>(file.data())),
                            cv::IMREAD_UNCHANGED),
               small, cv::Size(160, 120), 0, 0, cv::INTER_AREA);
    std::vector<uint8_t> before;
    cv::imencode(".jpg", small, before, {cv::IMWRITE_JPEG_QUALITY, 85});
    ASSERT_EQ(decoder.decode(file.data(), file.size(), into), std::nullopt);
    const auto now = encoder.encode(resize(into, 160, 120), 85);
    EXPECT_EQ(std::vector<uint8_t>(now.begin(), now.end()), before);
  }
}

// A thumbnail from the inverse DCT at 1/4 is the resize of the whole decode within JPEG's own
// error: each output pixel is its 4×4 block's DC-weighted mean, INTER_AREA's is the block's
// mean of the decoded pixels.
TEST(JpegScaledDecode, AThumbnailIsTheSmallestScaleOfAtLeastItsSize) {
  JpegDecoder decoder;
  Image small, whole;
  for (const Image& f : rendered_frames(640, 480)) {
    const std::vector<uint8_t> file = turbo_jpeg(f, 80);
    ASSERT_EQ(decoder.decode_at_least(file.data(), file.size(), 160, 120, small), std::nullopt);
    ASSERT_EQ(small.width, 160);
    ASSERT_EQ(small.height, 120);
    ASSERT_EQ(small.channels, 3);
    ASSERT_EQ(decoder.decode(file.data(), file.size(), whole), std::nullopt);
    const Image resized = resize(whole, 160, 120);
    double total = 0;
    for (size_t i = 0; i < small.pixels.size(); ++i) total += std::abs(small.pixels[i] - resized.pixels[i]);
    EXPECT_LT(total / static_cast<double>(small.pixels.size()), 3.0) << "mean absolute difference in levels";
    ASSERT_EQ(decoder.decode_at_least(file.data(), file.size(), 100, 100, small), std::nullopt);
    EXPECT_EQ(small.width, 160) << "1/8 (80x60) is too small for 100x100; 1/4 is the smallest that is not";
    ASSERT_EQ(decoder.decode_at_least(file.data(), file.size(), 161, 120, small), std::nullopt);
    EXPECT_EQ(small.width, 240) << "just over a quarter's width: 3/8";
    ASSERT_EQ(decoder.decode_at_least(file.data(), file.size(), 1000, 1000, small), std::nullopt);
    EXPECT_EQ(small.width, 640) << "no scale is that large: the whole image";
    EXPECT_TRUE(small.pixels == whole.pixels) << "and at scale 1 the whole decode's pixels";
  }
}

// What the turbo path does not take gets decode_image's answer, whole or its error.
TEST(JpegScaledDecode, DamagedFilesAndOtherFormatsGetDecodeImagesAnswer) {
  JpegDecoder decoder;
  Image small;
  const std::vector<uint8_t> junk{0xFF, 0xD8, 0xFF, 0x00, 1, 2, 3, 4};
  EXPECT_EQ(decoder.decode_at_least(junk.data(), junk.size(), 160, 120, small), decode_image(junk).error());
  EXPECT_EQ(decoder.decode_at_least(nullptr, 0, 160, 120, small), std::string("empty image buffer"));
  const Image f = rendered_frames(640, 480).front();
  std::vector<uint8_t> png;
  cv::Mat mat(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.pixels.data()));
  cv::imencode(".png", mat, png);
  ASSERT_EQ(decoder.decode_at_least(png.data(), png.size(), 160, 120, small), std::nullopt);
  EXPECT_EQ(small.width, 640) << "a PNG is decoded whole";
}

}  // namespace
}  // namespace fsnav::sim_bridge
