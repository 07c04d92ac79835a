#pragma once
// JPEG decoding through libjpeg-turbo's TurboJPEG API into a caller's Image, its buffer reused:
// no OpenCV matrix, no BGR→RGB pass and no copy, and no allocation once the buffer is large
// enough.
//
// The same pixels as decode_image (OpenCV's cv::imdecode, then BGR→RGB): both run the same
// libjpeg-turbo 2.1.5 with libjpeg's defaults (the accurate integer (islow) IDCT, fancy
// upsampling), OpenCV into BGR and this into RGB, the same colour conversion with the channels
// stored in another order. tests/common/test_jpeg_decoder.cpp compares both on rendered
// frames, thumbnails, crops and grey images. What this decoder does not take cleanly (not a
// JPEG, a colour space other than YCbCr or grey, any libjpeg warning or error, a size OpenCV
// refuses) goes to decode_image, so every other input gets exactly decode_image's answer.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "fsnav/common/image.hpp"

namespace fsnav {

class JpegDecoder {
 public:
  JpegDecoder();  // throws std::runtime_error when libjpeg-turbo cannot make a decompressor
  ~JpegDecoder();
  JpegDecoder(const JpegDecoder&) = delete;
  JpegDecoder& operator=(const JpegDecoder&) = delete;

  // decode_image(data, size) into `into`: None when decoded, else decode_image's error (and
  // `into` unspecified).
  std::optional<std::string> decode(const uint8_t* data, size_t size, Image& into);

  // The image at the smallest of libjpeg-turbo's DCT scales (1/8 to 1) that is still at least
  // min_width × min_height (the whole image when none is that small): the inverse DCT makes
  // the smaller image itself, so a thumbnail costs a fraction of a whole decode and of a
  // resize after it. Not decode_image's pixels unless the scale is 1. What the turbo path
  // does not take cleanly is decoded whole by decode_image, as decode(); errors as decode().
  std::optional<std::string> decode_at_least(const uint8_t* data, size_t size, int min_width, int min_height,
                                             Image& into);

 private:
  bool decode_turbo(const uint8_t* data, size_t size, int min_width, int min_height, Image& into);

  void* handle_;  // tjhandle (turbojpeg.h stays inside jpeg_decoder.cpp)
};

}  // namespace fsnav
