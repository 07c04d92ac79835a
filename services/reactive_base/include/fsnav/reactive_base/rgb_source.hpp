#pragma once
// Where the base gets a step's colour image that its observation left out (RgbEncoding::OnRequest):
// from whoever published the observation, asked while the step is current. BaseNode asks the sim
// over fsnav/sensors/frame_request; tests hand in their own.
#include <cstdint>
#include <string>
#include <vector>

#include "fsnav/common/expected.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

class RgbSource {
 public:
  virtual ~RgbSource() = default;
  // The image of step `step` into `bytes` (reused across steps), and its encoding (Jpeg or
  // Rgb8); or why there is none.
  virtual Expected<RgbEncoding, std::string> fetch(long step, std::vector<uint8_t>& bytes) = 0;
};

}  // namespace fsnav::reactive_base
