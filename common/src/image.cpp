#include "fsnav/common/image.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fsnav/common/jpeg_encoder.hpp"

namespace fsnav {

namespace {
// A cv::Mat header over the image's pixels (no copy), in OpenCV's BGR order when colour.
cv::Mat as_mat(const Image& image) {
  return cv::Mat(image.height, image.width, CV_8UC(image.channels), const_cast<uint8_t*>(image.pixels.data()));
}

cv::Mat to_bgr(const Image& image) {
  cv::Mat out;
  if (image.channels == 3)
    cv::cvtColor(as_mat(image), out, cv::COLOR_RGB2BGR);
  else
    out = as_mat(image);
  return out;
}

Image from_mat(const cv::Mat& mat) {
  Image out = make_image(mat.cols, mat.rows, mat.channels());
  cv::Mat target(mat.rows, mat.cols, mat.type(), out.pixels.data());
  mat.copyTo(target);
  return out;
}
}  // namespace

Image make_image(int width, int height, int channels) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.assign(static_cast<size_t>(width) * height * channels, 0);
  return image;
}

std::vector<uint8_t> encode_jpeg(const Image& image, int quality) {
  JpegEncoder encoder;
  const std::span<const uint8_t> bytes = encoder.encode(image, quality);
  return {bytes.begin(), bytes.end()};
}

std::vector<uint8_t> encode_png(const Image& image) {
  std::vector<uint8_t> out;
  cv::imencode(".png", to_bgr(image), out);
  return out;
}

std::vector<uint8_t> encode_png16(const std::vector<uint16_t>& values, int width, int height) {
  cv::Mat mat(height, width, CV_16UC1, const_cast<uint16_t*>(values.data()));
  std::vector<uint8_t> out;
  cv::imencode(".png", mat, out);
  return out;
}

namespace {
// A JPEG or PNG as an 8-bit BGR (or grey) Mat; an error names the problem.
Expected<cv::Mat, std::string> decode_bgr(const uint8_t* data, size_t size) {
  if (data == nullptr || size == 0) return unexpected(std::string("empty image buffer"));
  const cv::Mat buffer(1, static_cast<int>(size), CV_8UC1, const_cast<uint8_t*>(data));
  cv::Mat decoded = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  if (decoded.empty()) return unexpected(std::string("not a decodable JPEG or PNG image"));
  if (decoded.depth() != CV_8U) return unexpected(std::string("not an 8-bit image"));
  if (decoded.channels() == 4) cv::cvtColor(decoded, decoded, cv::COLOR_BGRA2BGR);
  return decoded;
}

cv::Mat resized(const cv::Mat& image, int width, int height) {
  cv::Mat out;
  cv::resize(image, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return out;
}
}  // namespace

Expected<Image, std::string> decode_image(const uint8_t* data, size_t size) {
  auto decoded = decode_bgr(data, size);
  if (!decoded) return unexpected(decoded.error());
  cv::Mat& image = decoded.value();
  if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2RGB);
  return from_mat(image);
}

Image resize(const Image& image, int width, int height) { return from_mat(resized(as_mat(image), width, height)); }

Image crop(const Image& image, int x0, int y0, int x1, int y1) {
  x0 = std::clamp(x0, 0, image.width - 1);
  y0 = std::clamp(y0, 0, image.height - 1);
  x1 = std::clamp(x1, x0 + 1, image.width);
  y1 = std::clamp(y1, y0 + 1, image.height);
  return from_mat(as_mat(image)(cv::Rect(x0, y0, x1 - x0, y1 - y0)).clone());
}

bool write_file(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

Expected<std::vector<uint8_t>, std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return unexpected(path + ": cannot open");
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

}  // namespace fsnav
