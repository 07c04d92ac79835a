#include "fsnav/common/jpeg_decoder.hpp"

#include <turbojpeg.h>

#include <limits>
#include <stdexcept>
#include <utility>

namespace fsnav {

namespace {
// OpenCV's default limits on a decoded image (CV_IO_MAX_IMAGE_WIDTH/HEIGHT/PIXELS): beyond
// them cv::imdecode refuses, so such a file goes to decode_image for its answer.
constexpr long kMaxSide = 1L << 20;
constexpr long kMaxPixels = 1L << 30;
}  // namespace

JpegDecoder::JpegDecoder() : handle_(tjInitDecompress()) {
  if (!handle_) throw std::runtime_error(std::string("JPEG decoder: ") + tjGetErrorStr2(nullptr));
}

JpegDecoder::~JpegDecoder() { tjDestroy(handle_); }

std::optional<std::string> JpegDecoder::decode(const uint8_t* data, size_t size, Image& into) {
  return decode_at_least(data, size, std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), into);
}

std::optional<std::string> JpegDecoder::decode_at_least(const uint8_t* data, size_t size, int min_width,
                                                        int min_height, Image& into) {
  if (data != nullptr && size > 0 && decode_turbo(data, size, min_width, min_height, into)) return std::nullopt;
  auto decoded = decode_image(data, size);
  if (!decoded) return decoded.error();
  into = std::move(decoded.value());
  return std::nullopt;
}

namespace {

// The smallest scaled size of width × height that is at least min_width × min_height; the
// whole size when no scale is that small.
std::pair<int, int> scaled_size(int width, int height, int min_width, int min_height) {
  int count = 0;
  const tjscalingfactor* factors = tjGetScalingFactors(&count);
  std::pair<int, int> best{width, height};
  for (int i = 0; factors && i < count; ++i) {
    const int w = TJSCALED(width, factors[i]), h = TJSCALED(height, factors[i]);
    const bool smaller = static_cast<long>(w) * h < static_cast<long>(best.first) * best.second;
    if (w >= min_width && h >= min_height && smaller) best = {w, h};
  }
  return best;
}

}  // namespace

bool JpegDecoder::decode_turbo(const uint8_t* data, size_t size, int min_width, int min_height, Image& into) {
  int width = 0, height = 0, subsampling = 0, colour_space = 0;
  if (tjDecompressHeader3(handle_, data, static_cast<unsigned long>(size), &width, &height, &subsampling,
                          &colour_space) != 0)
    return false;
  if (colour_space != TJCS_YCbCr && colour_space != TJCS_GRAY) return false;
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide ||
      static_cast<long>(width) * height > kMaxPixels)
    return false;
  const auto [out_width, out_height] = scaled_size(width, height, min_width, min_height);
  const int channels = colour_space == TJCS_GRAY ? 1 : 3;
  into.width = out_width;
  into.height = out_height;
  into.channels = channels;
  into.pixels.resize(static_cast<size_t>(out_width) * out_height * channels);  // no fill once the buffer is this large
  // The accurate IDCT and fancy upsampling are TurboJPEG's defaults, as libjpeg's; a warning
  // (a truncated or damaged file, which OpenCV may still decode) stops here and OpenCV answers.
  return tjDecompress2(handle_, data, static_cast<unsigned long>(size), into.pixels.data(), out_width,
                       out_width * channels, out_height, channels == 1 ? TJPF_GRAY : TJPF_RGB,
                       TJFLAG_ACCURATEDCT | TJFLAG_STOPONWARNING) == 0;
}

}  // namespace fsnav
