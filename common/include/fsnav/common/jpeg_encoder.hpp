#pragma once
// JPEG encoding through libjpeg-turbo's TurboJPEG API, straight from interleaved RGB (or grey)
// pixels: no colour-order conversion and no copy into an OpenCV matrix first.
//
// Same bytes as OpenCV's cv::imencode(".jpg", ..., {IMWRITE_JPEG_QUALITY, q}) of the same pixels
// (what encode_jpeg used before): both end in the same libjpeg-turbo with jpeg_set_defaults,
// jpeg_set_quality(q, force_baseline), 4:2:0 chroma subsampling for colour, the accurate
// integer (islow) DCT and no Huffman optimisation. tests/common/test_jpeg_encoder.cpp compares
// the two encoders' bytes on rendered frames. (TurboJPEG itself reads TJ_OPTIMIZE,
// TJ_ARITHMETIC, TJ_RESTART and TJ_PROGRESSIVE from the environment, which would change the
// bytes; nothing of ours sets them.)
#include <cstdint>
#include <span>
#include <vector>

#include "fsnav/common/image.hpp"

namespace fsnav {

class JpegEncoder {
 public:
  JpegEncoder();  // throws std::runtime_error when libjpeg-turbo cannot make a compressor
  ~JpegEncoder();
  JpegEncoder(const JpegEncoder&) = delete;
  JpegEncoder& operator=(const JpegEncoder&) = delete;

  // The JPEG of `image` (3 channels: RGB; 1: grey) at `quality` in [1, 100]. The bytes live
  // in this encoder's buffer, reused by the next call. Throws std::invalid_argument for an
  // empty image, another channel count or a quality out of range.
  std::span<const uint8_t> encode(const Image& image, int quality);

 private:
  void* handle_;                 // tjhandle (turbojpeg.h stays inside jpeg_encoder.cpp)
  std::vector<uint8_t> buffer_;  // tjBufSize of the largest image so far: never reallocated by the library
};

}  // namespace fsnav
