#include "fsnav/reactive_base/view_scan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>

namespace fsnav::reactive_base {

std::string validate_view(const CameraModel& camera, size_t depth_values) {
  if (camera.width <= 0 || camera.height <= 0) return "camera size must be positive";
  if (!(camera.fx > 0) || !(camera.fy > 0)) return "camera focal lengths must be positive";
  if (!(camera.hfov_rad > 0 && camera.hfov_rad < M_PI)) return "camera hfov_rad must be in (0, pi)";
  if (!(camera.max_depth_m > camera.min_depth_m) || camera.min_depth_m < 0) {
    return "camera depth range must satisfy 0 <= min_depth_m < max_depth_m";
  }
  if (!std::isfinite(camera.height_m) || !std::isfinite(camera.tilt_rad)) return "camera height/tilt not finite";
  const size_t expected = static_cast<size_t>(camera.width) * camera.height;
  if (depth_values != expected) {
    return "depth has " + std::to_string(depth_values) + " values, camera " + std::to_string(camera.width) + "x" +
           std::to_string(camera.height) + " needs " + std::to_string(expected);
  }
  return {};
}

Eigen::Vector3d back_project(const CameraModel& camera, const Pose3& pose, double u, double v, double depth_m) {
  return BackProjection(camera, pose)(u, v, depth_m);
}

BackProjection::BackProjection(const CameraModel& camera, const Pose3& pose)
    : camera_(camera),
      pose_(pose),
      cos_tilt_(std::cos(camera.tilt_rad)),
      sin_tilt_(std::sin(camera.tilt_rad)),
      cos_yaw_(std::cos(pose.yaw)),
      sin_yaw_(std::sin(pose.yaw)) {}

std::optional<ImagePoint> project(const CameraModel& camera, const Pose3& pose, const Eigen::Vector3d& point) {
  const double dx = point.x() - pose.x, dy = point.y() - pose.y;
  const double cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  const double forward = dx * cy + dy * sy, left = -dx * sy + dy * cy, up = point.z() - camera.height_m;
  const double c = std::cos(camera.tilt_rad), s = std::sin(camera.tilt_rad);
  const double cam_z = forward * c + up * s, cam_y = forward * s - up * c, cam_x = -left;
  if (cam_z <= 1e-6) return std::nullopt;
  return ImagePoint{camera.cx + camera.fx * cam_x / cam_z, camera.cy + camera.fy * cam_y / cam_z, cam_z};
}

bool in_clear_view(const CameraModel& camera, const Pose3& pose, std::span<const uint16_t> depth_mm,
                   const Eigen::Vector3d& point, double max_range_m, double occlusion_tolerance_m) {
  const std::optional<ImagePoint> at = project(camera, pose, point);
  if (!at || at->depth_m < camera.min_depth_m || at->depth_m > max_range_m) return false;
  // Near the image's edge an object is cut off and a detector often misses it: not a clear view.
  const double margin_u = 0.05 * camera.width, margin_v = 0.05 * camera.height;
  if (at->u < margin_u || at->v < margin_v || at->u >= camera.width - margin_u || at->v >= camera.height - margin_v)
    return false;
  const int u = static_cast<int>(at->u), v = static_cast<int>(at->v);
  const uint16_t mm = depth_mm[static_cast<size_t>(v) * camera.width + u];
  // No return: beyond the sensor's range, so nothing stands in front within it.
  return mm == 0 || mm * 0.001 >= at->depth_m - occlusion_tolerance_m;
}

int ViewScan::bin_of(double relative_bearing) const {
  const double half = hfov_rad / 2;
  if (relative_bearing < -half || relative_bearing > half) return -1;
  const double u = cx - fx * std::tan(relative_bearing);  // image column of that bearing
  return std::clamp(static_cast<int>(std::floor(u / stride)), 0, bins() - 1);
}

int ViewScan::clear_bin_of(double forward, double left) const {
  // atan2 and tan are within an ulp or two, and so are bin_cx and bin_fx, so bin_of's column
  // differs from (cx − fx·left/forward)/stride by some 1e-12 bins and its bearing from
  // atan(left/forward) by some 1e-15 rad: margins of 1e-6 bins and 1e-9 (relative, on the
  // tangent) leave no rounding able to cross an edge.
  if (!(forward > 0)) return kUndecided;
  const double tangent = left / forward;
  const double off_axis = std::abs(tangent);
  if (off_axis > tan_half_fov * (1 + kEdgeMargin)) return -1;
  if (off_axis >= tan_half_fov * (1 - kEdgeMargin)) return kUndecided;
  const double column = bin_cx - bin_fx * tangent;
  // A column below the margin (the image's first bin edge, or left of it) is left to bin_of;
  // above it, truncation is floor.
  if (!(column > kColumnMargin)) return kUndecided;
  const int below = static_cast<int>(column);
  if (column - below < kColumnMargin || below + 1 - column < kColumnMargin) return kUndecided;
  return std::min(below, bins() - 1);
}

float float_length(double squared, double a, double b) {
  const double root = std::sqrt(squared);
  uint64_t bits = 0;
  std::memcpy(&bits, &root, sizeof bits);
  // The 29 low mantissa bits are what rounding to a float drops; the midpoint between two
  // floats has them 1000…0 (the exponent boundaries do not matter: there a double and a float
  // change step together, and the midpoint below a power of two still looks like this).
  constexpr uint64_t kDropped = (uint64_t{1} << 29) - 1, kMidpoint = uint64_t{1} << 28, kMargin = 64;
  const uint64_t dropped = bits & kDropped;
  if (dropped + kMargin >= kMidpoint && dropped <= kMidpoint + kMargin) return static_cast<float>(std::hypot(a, b));
  return static_cast<float>(root);
}

namespace {
// Whether a length, given by its square, surely rounds (float(hypot)) to at most / at least a
// threshold, without the hypot. The relative margin on the squares (1e-9) is far above the
// rounding of the squares and of hypot (about an ulp of a double) and far below a float's
// step, so where it decides, float(hypot) falls on the same side; elsewhere the caller takes
// the hypot. Most of a view's lengths are decided, and need no hypot.
bool surely_shorter(double squared, double threshold) { return squared < threshold * threshold * (1 - 1e-9); }
bool surely_longer(double squared, double threshold) { return squared > threshold * threshold * (1 + 1e-9); }
}  // namespace

namespace {
// The bin of each sampled column of an untilted camera, or kUndecided where that is not sure;
// empty for a tilted camera (whose bins also depend on the row) or a pose too far out.
//
// Untilted (cos 0 = 1 and sin 0 = 0 exactly), back-projection gives a sample of depth d the
// forward f₀ = d and the left l₀ = −((u − cx)/fx)·d, so l₀/f₀ is the column's own tangent
// −(u − cx)/fx up to the last product's rounding, whatever the depth. scan_depth's forward
// and left come back from the world point (pose + rotated offset − pose, rotated back), whose
// roundings move each of them from f₀ and l₀ by at most about eps·(|x| + |y|) + 12·eps·(f₀ + |l₀|)
// (eps = 2⁻⁵², |x|, |y| the pose's coordinates; the sum over the rounded sums and products,
// and cos² + sin² ≠ 1 by 2 eps): `slack_per_depth` is that over d, doubled, at the nearest depth
// a sample can have. The tangent moves at most 2·slack·(1 + |tangent|), and clear_bin_of's
// column (bin_cx − bin_fx·tangent) bin_fx times that, plus its own roundings. Where the column
// so widened stays clear of the field of view's edge and of its bin's edges by clear_bin_of's
// margins, clear_bin_of answers that bin for every sample of the column; the others are left
// to it. (At an even stride the column is u/stride, half a bin from either edge.)
std::vector<int> untilted_column_bins(const CameraModel& camera, const ViewScan& scan, const Pose3& pose, int bins) {
  if (camera.tilt_rad != 0) return {};
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  // A sample's depth is at least 1 mm (0 is no return) and at least the camera's minimum.
  const double nearest = std::max(camera.min_depth_m, 0.0009);
  const double pose_size = std::abs(pose.x) + std::abs(pose.y);
  std::vector<int> column_bins;
  for (int u = scan.stride / 2; u < camera.width; u += scan.stride) {
    const double tangent = -((u - camera.cx) / camera.fx);
    const double off_axis = std::abs(tangent);
    const double slack_per_depth = 2 * kEps * (pose_size / nearest + 12 * (1 + off_axis));
    if (!(slack_per_depth < 1e-6)) return {};  // beyond the bound's first order: no shortcut
    const double tangent_error = 2 * slack_per_depth * (1 + off_axis) + 4 * kEps * off_axis;
    const double column = scan.bin_cx - scan.bin_fx * tangent;
    const double column_error =
        scan.bin_fx * tangent_error + 4 * kEps * (std::abs(scan.bin_cx) + scan.bin_fx * off_axis + std::abs(column));
    const double below = std::floor(column);
    const bool inside_view =
        off_axis + tangent_error < scan.tan_half_fov * (1 - ViewScan::kEdgeMargin) * (1 - 4 * kEps);
    const bool inside_bin = column - column_error > ViewScan::kColumnMargin && column < bins &&
                            column - below > column_error + ViewScan::kColumnMargin &&
                            below + 1 - column > column_error + ViewScan::kColumnMargin;
    column_bins.push_back(inside_view && inside_bin ? std::min(static_cast<int>(below), bins - 1)
                                                    : ViewScan::kUndecided);
  }
  return column_bins;
}
}  // namespace

ViewScan scan_depth(const CameraModel& camera, std::span<const uint16_t> depth_mm, const Pose3& pose,
                    const MapConfig& config) {
  ViewScan scan;
  scan_depth(camera, depth_mm, pose, config, scan);
  return scan;
}

namespace {
// What a depth sample contributes in the plane: its world point's x and y, its direction in
// the heading's frame (forward, left), its squared range and bearing bin, and its range once
// it was needed; for the depth `mm`. `listed`: the point is in the view's obstacle points.
struct PlanarSample {
  uint16_t mm = 0;  // 0: none yet
  double x = 0, y = 0, forward = 0, left = 0, squared = 0;
  int bin = -1;
  std::optional<float> range;
  bool listed = false;
};
}  // namespace

void scan_depth(const CameraModel& camera, std::span<const uint16_t> depth_mm, const Pose3& pose,
                const MapConfig& config, ViewScan& scan) {
  const int stride = config.depth_stride;
  scan.x = pose.x;
  scan.y = pose.y;
  scan.yaw = pose.yaw;
  scan.hfov_rad = camera.hfov_rad;
  scan.max_range_m = camera.max_depth_m / std::cos(camera.hfov_rad / 2);
  scan.cx = camera.cx;
  scan.fx = camera.fx;
  scan.stride = stride;
  scan.tan_half_fov = std::tan(camera.hfov_rad / 2);
  scan.bin_cx = camera.cx / stride;
  scan.bin_fx = camera.fx / stride;
  const int bins = std::max(1, camera.width / stride);
  std::vector<float> farthest_return(bins, 0.0f);
  std::vector<float> nearest_obstacle(bins, std::numeric_limits<float>::infinity());
  const double cos_yaw = std::cos(pose.yaw), sin_yaw = std::sin(pose.yaw);
  scan.reach_m.assign(bins, 0.0f);
  scan.obstacle_xy.clear();
  const BackProjection to_world(camera, pose);
  const std::vector<int> column_bins = untilted_column_bins(camera, scan, pose, bins);
  // Untilted, a sample's row enters only its height (its forward is its depth, cos 0 = 1 and
  // sin 0 = 0 exactly): a sample with the depth of its column's last one (a wall's, mostly)
  // has that one's x, y, direction, bin and range, the same values from the same operations,
  // and its obstacle point, if it has one, is that one's, listed once.
  const bool untilted = camera.tilt_rad == 0;
  const size_t columns = static_cast<size_t>((camera.width - stride / 2 + stride - 1) / stride);
  std::vector<PlanarSample> last_of_column(untilted ? columns : 0);
  PlanarSample tilted;
  std::vector<double> column_slopes;
  for (int u = stride / 2; u < camera.width; u += stride) column_slopes.push_back(to_world.column_slope(u));

  for (int v = stride / 2; v < camera.height; v += stride) {
    const double row_slope = to_world.row_slope(v);
    for (int u = stride / 2, column = 0; u < camera.width; u += stride, ++column) {
      const uint16_t mm = depth_mm[static_cast<size_t>(v) * camera.width + u];
      if (mm == 0) continue;
      const double depth = mm * 0.001;
      if (depth < camera.min_depth_m || depth > camera.max_depth_m) continue;
      PlanarSample& s = untilted ? last_of_column[static_cast<size_t>(column)] : tilted;
      double z = 0;
      if (s.mm == mm && untilted) {
        z = to_world.height_at(row_slope, depth);
      } else {
        const Eigen::Vector3d p = to_world.at(column_slopes[static_cast<size_t>(column)], row_slope, depth);
        z = p.z();
        const double dx = p.x() - pose.x, dy = p.y() - pose.y;
        s.mm = mm;
        s.x = p.x();
        s.y = p.y();
        s.forward = dx * cos_yaw + dy * sin_yaw;
        s.left = -dx * sin_yaw + dy * cos_yaw;
        s.bin = column_bins.empty() ? ViewScan::kUndecided : column_bins[static_cast<size_t>(column)];
        if (s.bin == ViewScan::kUndecided) s.bin = scan.clear_bin_of(s.forward, s.left);
        if (s.bin == ViewScan::kUndecided) s.bin = scan.bin_of(std::atan2(s.left, s.forward));
        s.squared = s.forward * s.forward + s.left * s.left;
        s.range.reset();
        s.listed = false;
      }
      const int bin = s.bin;
      if (bin < 0) continue;
      // The range only when it may move the bin's farthest return or nearest obstacle.
      const bool obstacle = z >= config.obstacle_min_height_m && z <= config.obstacle_max_height_m;
      const bool farther = !surely_shorter(s.squared, farthest_return[bin]);
      const bool nearer = obstacle && !surely_longer(s.squared, nearest_obstacle[bin]);
      if (farther || nearer) {
        if (!s.range) s.range = float_length(s.squared, s.forward, s.left);
        farthest_return[bin] = std::max(farthest_return[bin], *s.range);
        if (obstacle) nearest_obstacle[bin] = std::min(nearest_obstacle[bin], *s.range);
      }
      if (obstacle && !s.listed) {
        scan.obstacle_xy.emplace_back(s.x, s.y);
        s.listed = true;
      }
    }
  }
  for (int b = 0; b < bins; ++b) scan.reach_m[b] = std::min(farthest_return[b], nearest_obstacle[b]);
}

namespace {
// A cell's direction in the heading's frame, and whether it lies outside the view cone by more
// than a margin, without atan2: most of the cone's bounding box is outside it, and those cells
// need no bearing. The margin (1 mrad) dwarfs the rounding of both tests, so a cell it rejects
// bin_of rejects too.
class HeadingFrame {
 public:
  HeadingFrame(double yaw, double half_fov)
      : cos_yaw_(std::cos(yaw)),
        sin_yaw_(std::sin(yaw)),
        usable_(half_fov + 2 * kMarginRad < M_PI / 2),
        tan_edge_(usable_ ? std::tan(half_fov + kMarginRad) : 0) {}
  double forward(double dx, double dy) const { return dx * cos_yaw_ + dy * sin_yaw_; }
  double left(double dx, double dy) const { return -dx * sin_yaw_ + dy * cos_yaw_; }
  bool surely_outside(double dx, double dy, double forward, double left) const {
    if (!usable_ || (dx == 0 && dy == 0)) return false;  // atan2(0, 0) is 0: the heading's own cell
    return forward <= 0 || std::abs(left) > forward * tan_edge_;
  }

 private:
  static constexpr double kMarginRad = 1e-3;
  double cos_yaw_, sin_yaw_;
  bool usable_;
  double tan_edge_;
};
}  // namespace

std::vector<VisibleCell> visible_cells(const ViewScan& scan, const GridTransform& transform, int rows, int cols) {
  std::vector<VisibleCell> out;
  const float max_reach = scan.reach_m.empty() ? 0.0f : *std::max_element(scan.reach_m.begin(), scan.reach_m.end());
  if (max_reach <= 0) return out;
  const double reach = std::min<double>(max_reach, scan.max_range_m) + transform.resolution;
  // Bounding box of the cone: the apex plus points along its arc.
  double x_min = scan.x, x_max = scan.x, y_min = scan.y, y_max = scan.y;
  for (int i = 0; i <= 8; ++i) {
    const double a = scan.yaw - scan.hfov_rad / 2 + scan.hfov_rad * i / 8;
    x_min = std::min(x_min, scan.x + reach * std::cos(a));
    x_max = std::max(x_max, scan.x + reach * std::cos(a));
    y_min = std::min(y_min, scan.y + reach * std::sin(a));
    y_max = std::max(y_max, scan.y + reach * std::sin(a));
  }
  const Cell lo = transform.world_to_cell(x_min, y_min);
  const Cell hi = transform.world_to_cell(x_max, y_max);
  const int r0 = std::max(0, lo.row), r1 = std::min(rows - 1, hi.row);
  const int c0 = std::max(0, lo.col), c1 = std::min(cols - 1, hi.col);
  const float half_cell = static_cast<float>(transform.resolution / 2);
  out.reserve(static_cast<size_t>(std::max(0, r1 - r0 + 1)) * std::max(0, c1 - c0 + 1) / 2);
  const HeadingFrame heading(scan.yaw, scan.hfov_rad / 2);
  const auto bearing_of = [&](double cx, double cy) { return wrap_angle(std::atan2(cy, cx) - scan.yaw); };
  for (int r = r0; r <= r1; ++r) {
    const double cy = transform.origin_y + (r + 0.5) * transform.resolution - scan.y;
    for (int c = c0; c <= c1; ++c) {
      const double cx = transform.origin_x + (c + 0.5) * transform.resolution - scan.x;
      const double forward = heading.forward(cx, cy), left = heading.left(cx, cy);
      if (heading.surely_outside(cx, cy, forward, left)) continue;
      // The range (a square root) and the bearing (an atan2) only for the cells that are kept or
      // near an edge: a range surely beyond a threshold (the same as float(hypot) beyond it)
      // rejects the cell.
      const double squared = cx * cx + cy * cy;
      if (surely_longer(squared, reach)) continue;
      std::optional<float> range;
      const auto range_of = [&] { return float_length(squared, cx, cy); };
      if (!surely_shorter(squared, reach) && *(range = range_of()) > reach) continue;
      std::optional<double> bearing;
      int bin = scan.clear_bin_of(forward, left);
      if (bin == ViewScan::kUndecided) bin = scan.bin_of(*(bearing = bearing_of(cx, cy)));
      if (bin < 0) continue;
      const float bin_reach = scan.reach_m[bin];
      const float seen_up_to = bin_reach + half_cell;
      if (surely_longer(squared, seen_up_to)) continue;  // occluded or beyond what the view reached
      if (!range) range = range_of();
      if (*range > seen_up_to) continue;
      if (!bearing) bearing = bearing_of(cx, cy);
      out.push_back(VisibleCell{Cell{r, c}, *range, static_cast<float>(*bearing), *range < bin_reach - half_cell});
    }
  }
  return out;
}

}  // namespace fsnav::reactive_base
