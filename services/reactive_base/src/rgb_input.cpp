// The step's colour image, decoded once for the gate's crops and the memory's keyframes.
#include "fsnav/reactive_base/rgb_input.hpp"

#include <algorithm>
#include <string>

namespace fsnav::reactive_base {

std::optional<Image> decode_rgb(const StepInput& input, std::vector<std::string>& errors) {
  if (input.rgb.empty()) return std::nullopt;
  if (input.rgb_encoding == RgbEncoding::Rgb8) {
    const size_t expected = static_cast<size_t>(input.camera.width) * input.camera.height * 3;
    if (input.rgb.size() != expected) {
      errors.push_back("rgb8 image has " + std::to_string(input.rgb.size()) + " bytes, expected " +
                       std::to_string(expected));
      return std::nullopt;
    }
    Image image = make_image(input.camera.width, input.camera.height, 3);
    std::copy(input.rgb.begin(), input.rgb.end(), image.pixels.begin());
    return image;
  }
  auto decoded = decode_image(input.rgb.data(), input.rgb.size());
  if (!decoded) {
    errors.push_back("rgb jpeg: " + decoded.error());
    return std::nullopt;
  }
  return std::move(decoded.value());
}

std::optional<std::vector<uint8_t>> thumbnail_jpeg(const StepInput& input, int width, int height,
                                                   std::vector<std::string>& errors) {
  if (input.rgb.empty() || input.rgb_encoding == RgbEncoding::Rgb8) {
    auto rgb = decode_rgb(input, errors);
    if (!rgb) return std::nullopt;
    return encode_jpeg(resize(*rgb, width, height));
  }
  auto thumbnail = jpeg_thumbnail(input.rgb.data(), input.rgb.size(), width, height);
  if (!thumbnail) {
    errors.push_back("rgb jpeg: " + thumbnail.error());
    return std::nullopt;
  }
  return std::move(thumbnail.value());
}

}  // namespace fsnav::reactive_base
