#include "fsnav/reactive/detection.hpp"

#include <algorithm>
#include <cmath>

#include "fsnav/reactive/view_scan.hpp"

namespace fsnav::reactive {
namespace {
// Boxes are sampled on a grid of about this many pixels per side.
constexpr int kSamplesPerSide = 12;
}  // namespace

std::string validate_detection(const DetectionInput& detection, const CameraModel& camera) {
  const BoxPx& b = detection.box;
  if (detection.category.empty()) return "detection without a category";
  if (!(detection.score >= 0 && detection.score <= 1)) return "detection score outside [0, 1]";
  if (b.x0 < 0 || b.y0 < 0 || b.x1 > camera.width || b.y1 > camera.height || b.x1 <= b.x0 || b.y1 <= b.y0) {
    return "detection box [" + std::to_string(b.x0) + "," + std::to_string(b.y0) + "," + std::to_string(b.x1) +
           "," + std::to_string(b.y1) + "] is empty or outside the " + std::to_string(camera.width) + "x" +
           std::to_string(camera.height) + " image";
  }
  if (!std::isfinite(detection.median_depth_m) || detection.median_depth_m < 0) return "detection depth invalid";
  return {};
}

std::vector<Eigen::Vector3d> detection_points(const DetectionInput& detection, const CameraModel& camera,
                                              const Pose3& pose, std::span<const uint16_t> depth_mm,
                                              double band_m, double min_height_m) {
  const BoxPx& b = detection.box;
  const int step_u = std::max(1, (b.x1 - b.x0) / kSamplesPerSide);
  const int step_v = std::max(1, (b.y1 - b.y0) / kSamplesPerSide);
  struct Sample {
    int u, v;
    double depth;
  };
  std::vector<Sample> samples;
  for (int v = b.y0; v < b.y1; v += step_v) {
    for (int u = b.x0; u < b.x1; u += step_u) {
      const uint16_t mm = depth_mm[static_cast<size_t>(v) * camera.width + u];
      const double d = mm * 0.001;
      if (mm == 0 || d < camera.min_depth_m || d > camera.max_depth_m) continue;
      samples.push_back(Sample{u, v, d});
    }
  }
  if (samples.empty()) return {};
  double median = detection.median_depth_m;
  if (median <= 0) {
    std::vector<double> depths;
    for (const Sample& s : samples) depths.push_back(s.depth);
    std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
    median = depths[depths.size() / 2];
  }
  std::vector<Eigen::Vector3d> points;
  for (const Sample& s : samples) {
    if (std::abs(s.depth - median) > band_m) continue;
    const Eigen::Vector3d p = back_project(camera, pose, s.u, s.v, s.depth);
    if (p.z() >= min_height_m) points.push_back(p);
  }
  return points;
}

}  // namespace fsnav::reactive
