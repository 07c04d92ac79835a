#pragma once
// The step's colour image (raw RGB8 or JPEG on the wire) as an Image.
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

// None when the step carries no image, or when it is malformed (the reason added to `errors`).
std::optional<Image> decode_rgb(const StepInput& input, std::vector<std::string>& errors);
// The image shrunk to width×height as JPEG: encode_jpeg(resize(*decode_rgb(...))), byte for
// byte, a JPEG on the wire without its full-size RGB copy. None as for decode_rgb.
std::optional<std::vector<uint8_t>> thumbnail_jpeg(const StepInput& input, int width, int height,
                                                   std::vector<std::string>& errors);

}  // namespace fsnav::reactive_base
