// The step's colour image, decoded once for the gate's crops and the memory's keyframes.
#include "fsnav/reactive_base/rgb_input.hpp"

#include <algorithm>
#include <string>

#include "fsnav/reactive_base/rgb_source.hpp"

namespace fsnav::reactive_base {

bool StepRgb::encoded(std::span<const uint8_t>& bytes, RgbEncoding& encoding) {
  if (input_.rgb_encoding != RgbEncoding::OnRequest) {
    bytes = input_.rgb;
    encoding = input_.rgb_encoding;
    return !bytes.empty();
  }
  if (!fetch_tried_) {
    fetch_tried_ = true;
    if (!input_.rgb_source) {
      error_ = "rgb on request, and nobody to ask for it";
    } else if (auto fetched = input_.rgb_source->fetch(input_.step, buffers_.fetched)) {
      if (*fetched == RgbEncoding::OnRequest) error_ = "rgb on request: the reply was on request again";
      else fetched_encoding_ = *fetched;
    } else {
      error_ = "rgb on request: " + fetched.error();
    }
  }
  if (!fetched_encoding_) return false;
  bytes = buffers_.fetched;
  encoding = *fetched_encoding_;
  return !bytes.empty();
}

const Image* StepRgb::image() {
  if (tried_) return decoded_ ? &buffers_.pixels : nullptr;
  tried_ = true;
  std::span<const uint8_t> bytes;
  RgbEncoding encoding = RgbEncoding::Jpeg;
  if (!encoded(bytes, encoding)) return nullptr;
  Image& pixels = buffers_.pixels;
  if (encoding == RgbEncoding::Rgb8) {
    const size_t expected = static_cast<size_t>(input_.camera.width) * input_.camera.height * 3;
    if (bytes.size() != expected) {
      error_ = "rgb8 image has " + std::to_string(bytes.size()) + " bytes, expected " + std::to_string(expected);
      return nullptr;
    }
    pixels.width = input_.camera.width;
    pixels.height = input_.camera.height;
    pixels.channels = 3;
    pixels.pixels.assign(bytes.begin(), bytes.end());
  } else if (auto problem = buffers_.decoder.decode(bytes.data(), bytes.size(), pixels)) {
    error_ = "rgb jpeg: " + *problem;
    return nullptr;
  }
  decoded_ = true;
  return &pixels;
}

std::vector<uint8_t> StepRgb::encode(const Image& image) {
  const std::span<const uint8_t> bytes = buffers_.encoder.encode(image, kImageJpegQuality);
  return {bytes.begin(), bytes.end()};
}

std::optional<std::vector<uint8_t>> StepRgb::thumbnail_jpeg(int width, int height) {
  std::span<const uint8_t> bytes;
  RgbEncoding encoding = RgbEncoding::Jpeg;
  if (!encoded(bytes, encoding)) return std::nullopt;
  if (encoding == RgbEncoding::Rgb8) {
    const Image* rgb = image();
    if (!rgb) return std::nullopt;
    return encode(resize(*rgb, width, height));
  }
  Image& small = buffers_.thumbnail;
  if (auto problem = buffers_.decoder.decode_at_least(bytes.data(), bytes.size(), width, height, small)) {
    error_ = "rgb jpeg: " + *problem;
    return std::nullopt;
  }
  if (small.width == width && small.height == height) return encode(small);
  return encode(resize(small, width, height));
}

}  // namespace fsnav::reactive_base
