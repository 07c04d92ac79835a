#pragma once
// Image helpers over plain buffers (OpenCV stays inside image.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "fsnav/common/expected.hpp"

namespace fsnav {

// Interleaved 8-bit image, RGB order when channels == 3.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 3;
  std::vector<uint8_t> pixels;

  uint8_t* at(int row, int col) { return &pixels[(static_cast<size_t>(row) * width + col) * channels]; }
  const uint8_t* at(int row, int col) const { return &pixels[(static_cast<size_t>(row) * width + col) * channels]; }
};

Image make_image(int width, int height, int channels = 3);

// Through a JpegEncoder made for the call (jpeg_encoder.hpp; keep one to encode many frames).
std::vector<uint8_t> encode_jpeg(const Image& image, int quality = 85);
std::vector<uint8_t> encode_png(const Image& image);
// 16-bit single-channel PNG (depth in millimetres).
std::vector<uint8_t> encode_png16(const std::vector<uint16_t>& values, int width, int height);
// Decodes JPEG or PNG into RGB (or grey when the file is grey); an error names the problem.
Expected<Image, std::string> decode_image(const uint8_t* data, size_t size);
inline Expected<Image, std::string> decode_image(const std::vector<uint8_t>& bytes) {
  return decode_image(bytes.data(), bytes.size());
}
Image resize(const Image& image, int width, int height);
Image crop(const Image& image, int x0, int y0, int x1, int y1);

bool write_file(const std::string& path, const std::vector<uint8_t>& bytes);
Expected<std::vector<uint8_t>, std::string> read_file(const std::string& path);

}  // namespace fsnav
