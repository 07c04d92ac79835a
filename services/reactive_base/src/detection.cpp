#include "fsnav/reactive_base/detection.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "fsnav/reactive_base/mask.hpp"
#include "fsnav/reactive_base/view_scan.hpp"

namespace fsnav::reactive_base {
namespace {
// Boxes (and masks) are sampled on a grid of about this many pixels per side.
constexpr int kSamplesPerSide = 12;

struct Sample {
  int u, v;
  double depth;
};

// The depth of pixel (u, v) in metres, or 0 when it has none within the camera's range.
double depth_at(const CameraModel& camera, std::span<const uint16_t> depth_mm, int u, int v) {
  const uint16_t mm = depth_mm[static_cast<size_t>(v) * camera.width + u];
  const double d = mm * 0.001;
  return mm == 0 || d < camera.min_depth_m || d > camera.max_depth_m ? 0.0 : d;
}

std::vector<Sample> box_samples(const BoxPx& b, const CameraModel& camera, std::span<const uint16_t> depth_mm) {
  const int step_u = std::max(1, (b.x1 - b.x0) / kSamplesPerSide);
  const int step_v = std::max(1, (b.y1 - b.y0) / kSamplesPerSide);
  std::vector<Sample> samples;
  for (int v = b.y0; v < b.y1; v += step_v) {
    for (int u = b.x0; u < b.x1; u += step_u) {
      if (const double d = depth_at(camera, depth_mm, u, v); d > 0) samples.push_back(Sample{u, v, d});
    }
  }
  return samples;
}

// The inside pixels of `inside` (the box's flags) on a grid of one pixel in `step`, so that
// a mask yields about as many samples as a box of its area.
std::vector<Sample> mask_samples(const BoxPx& b, const std::vector<uint8_t>& inside, const CameraModel& camera,
                                 std::span<const uint16_t> depth_mm) {
  const int width = b.x1 - b.x0, height = b.y1 - b.y0;
  const auto pixels = static_cast<double>(count_inside(inside));
  const int step = std::max(1, static_cast<int>(std::sqrt(pixels) / kSamplesPerSide));
  std::vector<Sample> samples;
  for (int row = 0; row < height; row += step)
    for (int x = 0; x < width; x += step) {
      if (!inside[static_cast<size_t>(row) * width + x]) continue;
      const int u = b.x0 + x, v = b.y0 + row;
      if (const double d = depth_at(camera, depth_mm, u, v); d > 0) samples.push_back(Sample{u, v, d});
    }
  return samples;
}

// The largest single-linkage cluster of `points` at `tolerance_m` (DBSCAN with one point per
// core, which is what VLFM's filter amounts to on a sparse sample). A detection holds at
// most a few hundred points, so the quadratic pass is cheap.
std::vector<Eigen::Vector3d> largest_cluster(const std::vector<Eigen::Vector3d>& points, double tolerance_m) {
  std::vector<size_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), size_t{0});
  const auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double tolerance_sq = tolerance_m * tolerance_m;
  for (size_t i = 0; i < points.size(); ++i) {
    // i's root, followed through the merges below (each makes j's root i's), so that a pair
    // within the tolerance costs one root lookup, not two; path halving moves no root, so the
    // roots, and the cluster, are those of parent[root(i)] = root(j) for each such pair.
    size_t root_of_i = root(i);
    for (size_t j = i + 1; j < points.size(); ++j) {
      if (!((points[i] - points[j]).squaredNorm() <= tolerance_sq)) continue;
      const size_t root_of_j = root(j);
      parent[root_of_i] = root_of_j;
      root_of_i = root_of_j;
    }
  }
  std::vector<size_t> members(points.size(), 0);
  for (size_t i = 0; i < points.size(); ++i) ++members[root(i)];
  const size_t largest = static_cast<size_t>(std::max_element(members.begin(), members.end()) - members.begin());
  std::vector<Eigen::Vector3d> cluster;
  for (size_t i = 0; i < points.size(); ++i)
    if (root(i) == largest) cluster.push_back(points[i]);
  return cluster;
}

// The object's points from its mask, as VLFM builds its object cloud from MobileSAM masks:
// the mask eroded by `mask_erosion_px` (what a boundary error lets in of the background or
// of an occluder lies along the mask's edge), back-projected, above the floor, and only the
// largest cluster at `mask_cluster_m` (a leak into a touching object, or a strip of what
// stands in front, is a cluster of its own). A mask the erosion empties (a thin or distant
// object) is used whole.
std::vector<Eigen::Vector3d> mask_points(const DetectionInput& detection, const CameraModel& camera, const Pose3& pose,
                                         std::span<const uint16_t> depth_mm, const ObjectConfig& objects) {
  const BoxPx& b = detection.box;
  const std::vector<uint8_t> whole = decode_mask(detection.mask_runs, b.x1 - b.x0, b.y1 - b.y0);
  std::vector<Sample> samples =
      mask_samples(b, erode_mask(whole, b.x1 - b.x0, b.y1 - b.y0, objects.mask_erosion_px), camera, depth_mm);
  if (samples.empty()) samples = mask_samples(b, whole, camera, depth_mm);
  std::vector<Eigen::Vector3d> points;
  const BackProjection to_world(camera, pose);
  for (const Sample& s : samples) {
    const Eigen::Vector3d p = to_world(s.u, s.v, s.depth);
    if (p.z() >= objects.min_point_height_m) points.push_back(p);
  }
  return largest_cluster(points, objects.mask_cluster_m);
}

double median_depth(const std::vector<Sample>& samples) {
  std::vector<double> depths;
  for (const Sample& s : samples) depths.push_back(s.depth);
  std::nth_element(depths.begin(), depths.begin() + static_cast<long>(depths.size() / 2), depths.end());
  return depths[depths.size() / 2];
}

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
  if (!detection.mask_runs.empty()) {
    const std::string problem = validate_mask(detection.mask_runs, b.x1 - b.x0, b.y1 - b.y0);
    if (!problem.empty()) return "detection of " + detection.category + ": " + problem;
  }
  return {};
}

std::vector<Eigen::Vector3d> detection_points(const DetectionInput& detection, const CameraModel& camera,
                                              const Pose3& pose, std::span<const uint16_t> depth_mm,
                                              const ObjectConfig& objects) {
  if (!detection.mask_runs.empty()) return mask_points(detection, camera, pose, depth_mm, objects);
  const std::vector<Sample> samples = box_samples(detection.box, camera, depth_mm);
  if (samples.empty()) return {};
  // The detector's median when it sent one, else the box's own.
  const double median = detection.median_depth_m > 0 ? detection.median_depth_m : median_depth(samples);
  std::vector<Eigen::Vector3d> points;
  const BackProjection to_world(camera, pose);
  for (const Sample& s : samples) {
    if (std::abs(s.depth - median) > objects.depth_band_m) continue;
    const Eigen::Vector3d p = to_world(s.u, s.v, s.depth);
    if (p.z() >= objects.min_point_height_m) points.push_back(p);
  }
  return points;
}

}  // namespace fsnav::reactive_base
