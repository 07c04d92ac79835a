#pragma once
// The step's colour image (raw RGB8 or JPEG on the wire), decoded at most once per step for
// the gate's crops and the memory's keyframe thumbnail, into a buffer kept across steps.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/common/jpeg_decoder.hpp"
#include "fsnav/common/jpeg_encoder.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

// encode_jpeg's default quality: what the gate's crops and the memory's thumbnails have
// always been encoded at.
inline constexpr int kImageJpegQuality = 85;

// What the steps' images reuse: the TurboJPEG handles and the decoded pixels' buffer (a
// 640×480 frame is 900 KB: a fresh block each step is mmap'd, faulted in and zeroed).
struct ImageBuffers {
  JpegDecoder decoder;
  JpegEncoder encoder;
  Image pixels;
  Image thumbnail;              // the keyframe's DCT-scaled decode
  std::vector<uint8_t> fetched;  // an image sent on request (RgbEncoding::OnRequest)
};

// One step's colour image. Decoded on the first image() call (decode_image's pixels, through
// JpegDecoder), kept until the step ends; a StepRgb lives no longer than its StepInput. An image
// the observation left out (OnRequest) is fetched from the input's RgbSource the first time a
// keyframe or a crop wants it, once per step: on other steps nobody encodes or sends it.
class StepRgb {
 public:
  StepRgb(const StepInput& input, ImageBuffers& buffers) : input_(input), buffers_(buffers) {}
  StepRgb(const StepRgb&) = delete;
  StepRgb& operator=(const StepRgb&) = delete;

  // The decoded image; null when the step carries none, or when it is malformed (error() says why).
  const Image* image();
  // Why image() is null for an image that is there (or was to be sent on request); empty otherwise.
  const std::string& error() const { return error_; }
  // The JPEG of `image` (this step's, or a part or a resize of it) at kImageJpegQuality:
  // encode_jpeg's bytes, through the kept encoder.
  std::vector<uint8_t> encode(const Image& image);
  // The image shrunk to width×height as JPEG; None as for image(). A JPEG frame is decoded
  // for it at the smallest DCT scale of at least that size (640×480 → 160×120 at 1/4) and
  // resized only if that scale is not the size itself: a quarter of a whole decode and no
  // resize (docs/performance.md). A raw frame is resized.
  std::optional<std::vector<uint8_t>> thumbnail_jpeg(int width, int height);

 private:
  // The step's encoded image: the observation's, or the one fetched on request. False when the
  // step has none (error() says why when it should have had one).
  bool encoded(std::span<const uint8_t>& bytes, RgbEncoding& encoding);

  const StepInput& input_;
  ImageBuffers& buffers_;
  bool tried_ = false;
  bool decoded_ = false;
  bool fetch_tried_ = false;
  std::optional<RgbEncoding> fetched_encoding_;
  std::string error_;
};

}  // namespace fsnav::reactive_base
