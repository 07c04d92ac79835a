// The step's colour image, decoded once for the gate's crops and the memory's keyframes.
#include "fsnav/reactive_base/rgb_input.hpp"

#include <algorithm>
#include <string>

namespace fsnav::reactive_base {

const Image* StepRgb::image() {
  if (tried_ || input_.rgb.empty()) return decoded_ ? &buffers_.pixels : nullptr;
  tried_ = true;
  Image& pixels = buffers_.pixels;
  if (input_.rgb_encoding == RgbEncoding::Rgb8) {
    const size_t expected = static_cast<size_t>(input_.camera.width) * input_.camera.height * 3;
    if (input_.rgb.size() != expected) {
      error_ = "rgb8 image has " + std::to_string(input_.rgb.size()) + " bytes, expected " + std::to_string(expected);
      return nullptr;
    }
    pixels.width = input_.camera.width;
    pixels.height = input_.camera.height;
    pixels.channels = 3;
    pixels.pixels.assign(input_.rgb.begin(), input_.rgb.end());
  } else if (auto problem = buffers_.decoder.decode(input_.rgb.data(), input_.rgb.size(), pixels)) {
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
  if (input_.rgb_encoding == RgbEncoding::Rgb8 || input_.rgb.empty()) {
    const Image* rgb = image();
    if (!rgb) return std::nullopt;
    return encode(resize(*rgb, width, height));
  }
  Image& small = buffers_.thumbnail;
  if (auto problem = buffers_.decoder.decode_at_least(input_.rgb.data(), input_.rgb.size(), width, height, small)) {
    error_ = "rgb jpeg: " + *problem;
    return std::nullopt;
  }
  if (small.width == width && small.height == height) return encode(small);
  return encode(resize(small, width, height));
}

}  // namespace fsnav::reactive_base
