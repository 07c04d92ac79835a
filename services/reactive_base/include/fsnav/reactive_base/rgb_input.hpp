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

}  // namespace fsnav::reactive_base
