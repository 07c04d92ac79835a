// StepRgb with an image the observation left out (RgbEncoding::OnRequest): fetched from the
// step's RgbSource once, the first time a keyframe or a crop wants it, never on a step that
// wants neither; what the source sends is decoded as an observation's image would be; a
// source that fails, a missing source and a reply that is "on request" again are each an
// error that names the cause, with no image.
#include <gtest/gtest.h>

#include "fsnav/common/image.hpp"
#include "fsnav/reactive_base/rgb_input.hpp"
#include "fsnav/reactive_base/rgb_source.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

struct FakeSource final : RgbSource {
  std::vector<uint8_t> image;
  RgbEncoding encoding = RgbEncoding::Jpeg;
  std::string failure;
  std::vector<long> asked;

  Expected<RgbEncoding, std::string> fetch(long step, std::vector<uint8_t>& bytes) override {
    asked.push_back(step);
    if (!failure.empty()) return unexpected(failure);
    bytes = image;
    return encoding;
  }
};

struct OnRequest {
  FakeSource source;
  ImageBuffers buffers;
  StepInput input;

  OnRequest() {
    input.step = 7;
    input.camera = testing::test_camera(640, 480);
    input.rgb_encoding = RgbEncoding::OnRequest;
    input.rgb_source = &source;
    Image frame = make_image(640, 480, 3);
    for (size_t i = 0; i < frame.pixels.size(); ++i) frame.pixels[i] = static_cast<uint8_t>((i / 3) % 640 / 3);
    source.image = encode_jpeg(frame, 80);
  }
};

TEST(RgbOnRequest, AStepThatWantsNoImageAsksForNone) {
  OnRequest r;
  { StepRgb rgb(r.input, r.buffers); }
  EXPECT_TRUE(r.source.asked.empty());
}

TEST(RgbOnRequest, TheImageIsFetchedOnceForTheThumbnailAndTheCrops) {
  OnRequest r;
  StepRgb rgb(r.input, r.buffers);
  const auto thumbnail = rgb.thumbnail_jpeg(160, 120);
  ASSERT_TRUE(thumbnail) << rgb.error();
  auto small = decode_image(*thumbnail);
  ASSERT_TRUE(small);
  EXPECT_EQ(small->width, 160);
  const Image* whole = rgb.image();
  ASSERT_NE(whole, nullptr) << rgb.error();
  EXPECT_EQ(whole->width, 640);
  EXPECT_EQ(whole->height, 480);
  EXPECT_EQ(rgb.image(), whole);
  EXPECT_EQ(r.source.asked, std::vector<long>{7}) << "one request, for this step";
}

TEST(RgbOnRequest, ARawImageSentOnRequestIsRead) {
  OnRequest r;
  r.input.camera = testing::test_camera(4, 2);
  r.source.encoding = RgbEncoding::Rgb8;
  r.source.image.assign(4 * 2 * 3, 90);
  StepRgb rgb(r.input, r.buffers);
  const Image* image = rgb.image();
  ASSERT_NE(image, nullptr) << rgb.error();
  EXPECT_EQ(image->pixels, r.source.image);
  r.source.image.resize(5);  // the next step's reply is short
  StepRgb next(r.input, r.buffers);
  EXPECT_EQ(next.image(), nullptr);
  EXPECT_NE(next.error().find("rgb8 image has 5 bytes, expected 24"), std::string::npos) << next.error();
}

TEST(RgbOnRequest, AFailedRequestIsAnErrorThatSaysWhy) {
  OnRequest r;
  r.source.failure = "frame request: timeout";
  StepRgb rgb(r.input, r.buffers);
  EXPECT_FALSE(rgb.thumbnail_jpeg(160, 120));
  EXPECT_EQ(rgb.image(), nullptr);
  EXPECT_EQ(rgb.error(), "rgb on request: frame request: timeout");
  EXPECT_EQ(r.source.asked.size(), 1u) << "not asked again within the step";
}

TEST(RgbOnRequest, WithoutASourceOrWithAnotherPromiseThereIsNoImage) {
  OnRequest r;
  r.input.rgb_source = nullptr;
  StepRgb lone(r.input, r.buffers);
  EXPECT_EQ(lone.image(), nullptr);
  EXPECT_EQ(lone.error(), "rgb on request, and nobody to ask for it");
  r.input.rgb_source = &r.source;
  r.source.encoding = RgbEncoding::OnRequest;
  StepRgb again(r.input, r.buffers);
  EXPECT_EQ(again.image(), nullptr);
  EXPECT_EQ(again.error(), "rgb on request: the reply was on request again");
}

TEST(RgbOnRequest, DamagedBytesOnRequestAreTheDecodersError) {
  OnRequest r;
  r.source.image = {0xFF, 0xD8, 0xFF, 0x00, 1, 2, 3};
  StepRgb rgb(r.input, r.buffers);
  EXPECT_FALSE(rgb.thumbnail_jpeg(160, 120));
  EXPECT_EQ(rgb.error().rfind("rgb jpeg: ", 0), 0u) << rgb.error();
}

}  // namespace
}  // namespace fsnav::reactive_base
