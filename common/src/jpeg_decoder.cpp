#include "fsnav/common/jpeg_decoder.hpp"

#include <turbojpeg.h>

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
  if (data != nullptr && size > 0 && decode_turbo(data, size, into)) return std::nullopt;
  auto decoded = decode_image(data, size);
  if (!decoded) return decoded.error();
  into = std::move(decoded.value());
  return std::nullopt;
}

bool JpegDecoder::decode_turbo(const uint8_t* data, size_t size, Image& into) {
  int width = 0, height = 0, subsampling = 0, colour_space = 0;
  if (tjDecompressHeader3(handle_, data, static_cast<unsigned long>(size), &width, &height, &subsampling,
                          &colour_space) != 0)
    return false;
  if (colour_space != TJCS_YCbCr && colour_space != TJCS_GRAY) return false;
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide ||
      static_cast<long>(width) * height > kMaxPixels)
    return false;
  const int channels = colour_space == TJCS_GRAY ? 1 : 3;
  into.width = width;
  into.height = height;
  into.channels = channels;
  into.pixels.resize(static_cast<size_t>(width) * height * channels);  // no fill once the buffer is this large
  // The accurate IDCT and fancy upsampling are TurboJPEG's defaults, as libjpeg's; a warning
  // (a truncated or damaged file, which OpenCV may still decode) stops here and OpenCV answers.
  return tjDecompress2(handle_, data, static_cast<unsigned long>(size), into.pixels.data(), width, width * channels,
                       height, channels == 1 ? TJPF_GRAY : TJPF_RGB, TJFLAG_ACCURATEDCT | TJFLAG_STOPONWARNING) == 0;
}

}  // namespace fsnav
