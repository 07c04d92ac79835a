#pragma once
// Back-projection of one depth frame: obstacle points in the height band and, per bearing
// bin, how far the view reaches (occlusion), then the grid cells the view actually saw.
#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fsnav/common/expected.hpp"
#include "fsnav/common/geometry.hpp"
#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

// Checks the camera intrinsics and the depth buffer size; empty when valid.
std::string validate_view(const CameraModel& camera, size_t depth_values);

// A pixel with depth `depth_m` as a world point; z is the height above the floor.
Eigen::Vector3d back_project(const CameraModel& camera, const Pose3& pose, double u, double v, double depth_m);

// back_project for many pixels of one view: the tilt's and the heading's sine and cosine once
// (a step back-projects some 20 000 depth samples), the same arithmetic, so the same points.
class BackProjection {
 public:
  BackProjection(const CameraModel& camera, const Pose3& pose);
  Eigen::Vector3d operator()(double u, double v, double depth_m) const {
    return at(column_slope(u), row_slope(v), depth_m);
  }
  // The same in two steps: a pixel's offsets from the optical axis per metre of depth,
  // (u − cx)/fx and (v − cy)/fy (once per column and per row of a view), then its point at a
  // depth, or that point's z alone.
  double column_slope(double u) const { return (u - camera_.cx) / camera_.fx; }
  double row_slope(double v) const { return (v - camera_.cy) / camera_.fy; }
  Eigen::Vector3d at(double column_slope, double row_slope, double depth_m) const;
  double height_at(double row_slope, double depth_m) const;

 private:
  const CameraModel& camera_;
  const Pose3& pose_;
  double cos_tilt_, sin_tilt_, cos_yaw_, sin_yaw_;
};

// Inline: scan_depth calls these for every depth sample.
inline Eigen::Vector3d BackProjection::at(double column_slope, double row_slope, double depth_m) const {
  // Camera frame: x right, y down, z forward; tilt rotates it about x (positive looks up).
  const double cam_x = column_slope * depth_m;
  const double cam_y = row_slope * depth_m;
  const double cam_z = depth_m;
  const double forward = cam_z * cos_tilt_ + cam_y * sin_tilt_;
  const double left = -cam_x;
  return {pose_.x + forward * cos_yaw_ - left * sin_yaw_, pose_.y + forward * sin_yaw_ + left * cos_yaw_,
          height_at(row_slope, depth_m)};
}

inline double BackProjection::height_at(double row_slope, double depth_m) const {
  const double cam_y = row_slope * depth_m;
  const double cam_z = depth_m;
  const double up = -cam_y * cos_tilt_ + cam_z * sin_tilt_;
  return camera_.height_m + up;
}

// Where a world point (z above the floor) lands in the image: its pixel and its planar depth.
struct ImagePoint {
  double u = 0, v = 0, depth_m = 0;
};
// The inverse of back_project; nullopt behind the camera.
std::optional<ImagePoint> project(const CameraModel& camera, const Pose3& pose, const Eigen::Vector3d& point);

// True when `point` is in a clear view of this frame: inside the image (5 % from its edges),
// between the camera's minimum depth and `max_range_m`, and no surface of the depth image more
// than `occlusion_tolerance_m` in front of it (what stands there instead, or nothing, is seen).
bool in_clear_view(const CameraModel& camera, const Pose3& pose, std::span<const uint16_t> depth_mm,
                   const Eigen::Vector3d& point, double max_range_m, double occlusion_tolerance_m);

struct ViewScan {
  double x = 0;  // camera position and heading
  double y = 0;
  double yaw = 0;
  double hfov_rad = 0;
  double max_range_m = 0;
  // Bins follow the sampled image columns (uniform in tan(bearing), like the pixels), so
  // every bin receives depth samples.
  double cx = 0;
  double fx = 0;
  int stride = 1;
  // For clear_bin_of: tan(hfov_rad / 2), and cx and fx in bins (÷ stride).
  double tan_half_fov = 0;
  double bin_cx = 0;
  double bin_fx = 0;
  std::vector<float> reach_m;                 // per bearing bin: free up to here, occluded beyond
  // Points in the obstacle height band, in the order of the samples; a point that samples
  // further down its column repeat exactly (a wall seen at one depth) is listed once.
  std::vector<Eigen::Vector2d> obstacle_xy;

  int bins() const { return static_cast<int>(reach_m.size()); }
  // Bin of a bearing relative to the heading, or -1 outside the field of view.
  int bin_of(double relative_bearing) const;
  // bin_of for a direction in the heading's frame (`forward`, `left` of the heading) without
  // atan2 and tan: the bearing's tangent is left/forward. Where that lies within a margin of
  // a bin's edge or of the field of view's (far wider than the rounding of atan2, tan and the
  // heading's subtraction) the answer is kUndecided, and the caller takes bin_of of its bearing.
  static constexpr int kUndecided = -2;
  // Its margins: of a bin's edge, in bins, and of the field of view's, relative on the tangent.
  static constexpr double kColumnMargin = 1e-6, kEdgeMargin = 1e-9;
  int clear_bin_of(double forward, double left) const;
};

// float(hypot(a, b)) given squared = a·a + b·b, without the hypot: the square root of the
// rounded squares is within a few ulps (of a double) of the length, as hypot is, so both round
// to the same float unless the length lies within 64 ulps of a midpoint between two floats
// (about one length in four million), where the hypot is taken.
float float_length(double squared, double a, double b);

// Depth in millimetres (0 = no return) seen from `pose`. The caller validated the view.
ViewScan scan_depth(const CameraModel& camera, std::span<const uint16_t> depth_mm, const Pose3& pose,
                    const MapConfig& config);
// The same into `scan`, whose buffers (a step's some 10 000 obstacle points) are reused.
void scan_depth(const CameraModel& camera, std::span<const uint16_t> depth_mm, const Pose3& pose,
                const MapConfig& config, ViewScan& scan);

struct VisibleCell {
  Cell cell;
  float range_m = 0;
  float bearing_rad = 0;  // from the optical axis
  bool free = false;      // in front of the reached surface (the surface cell itself is not free)
};

// Cells of a rows×cols grid inside the view cone and not occluded.
std::vector<VisibleCell> visible_cells(const ViewScan& scan, const GridTransform& transform, int rows, int cols);

}  // namespace fsnav::reactive_base
