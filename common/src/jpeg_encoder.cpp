#include "fsnav/common/jpeg_encoder.hpp"

#include <turbojpeg.h>

#include <stdexcept>
#include <string>

namespace fsnav {

JpegEncoder::JpegEncoder() : handle_(tjInitCompress()) {
  if (!handle_) throw std::runtime_error(std::string("JPEG encoder: ") + tjGetErrorStr2(nullptr));
}

JpegEncoder::~JpegEncoder() { tjDestroy(handle_); }

std::span<const uint8_t> JpegEncoder::encode(const Image& image, int quality) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("JPEG encoder: empty image (" + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + ")");
  if (image.channels != 3 && image.channels != 1)
    throw std::invalid_argument("JPEG encoder: " + std::to_string(image.channels) + " channels: only 3 (RGB) or 1 (grey)");
  if (quality < 1 || quality > 100)
    throw std::invalid_argument("JPEG encoder: quality " + std::to_string(quality) + ": allowed 1 to 100");
  const bool colour = image.channels == 3;
  const int subsampling = colour ? TJSAMP_420 : TJSAMP_GRAY;  // libjpeg's default for YCbCr, as OpenCV's
  const unsigned long bound = tjBufSize(image.width, image.height, subsampling);
  if (buffer_.size() < bound) buffer_.resize(bound);
  unsigned char* out = buffer_.data();
  unsigned long size = buffer_.size();
  // TJFLAG_NOREALLOC: the library writes into our buffer (sized by tjBufSize, the worst case).
  if (tjCompress2(handle_, image.pixels.data(), image.width, image.width * image.channels, image.height,
                  colour ? TJPF_RGB : TJPF_GRAY, &out, &size, subsampling, quality,
                  TJFLAG_NOREALLOC | TJFLAG_ACCURATEDCT) != 0)
    throw std::runtime_error(std::string("JPEG encoder: ") + tjGetErrorStr2(handle_));
  return {buffer_.data(), size};
}

}  // namespace fsnav
