#pragma once
// A tiny synthetic world for tests and the benchmark: a floor grid of cells with heights
// (walls, furniture), one goal object, a pinhole depth renderer by ray marching, a detector
// that boxes the goal when it is in sight, and discrete motion with collisions. Unseen boxes
// (glass, say) block motion but never show in the depth.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base::testing {

struct Box {
  double x0, y0, x1, y1, height;
};

class SyntheticWorld {
 public:
  // `size_m` square world whose outside is walled; cells of `resolution_m`.
  SyntheticWorld(double size_m, double resolution_m = 0.05)
      : resolution_(resolution_m), cells_(static_cast<int>(size_m / resolution_m)),
        height_(static_cast<size_t>(cells_) * cells_, 0.0f), unseen_(height_.size(), 0) {
    add_box(Box{0, 0, size_m, resolution_ * 2, 2.5});
    add_box(Box{0, size_m - resolution_ * 2, size_m, size_m, 2.5});
    add_box(Box{0, 0, resolution_ * 2, size_m, 2.5});
    add_box(Box{size_m - resolution_ * 2, 0, size_m, size_m, 2.5});
  }

  void add_box(const Box& b) {
    for (int r = cell(b.y0); r < cell(b.y1); ++r) {
      for (int c = cell(b.x0); c < cell(b.x1); ++c) {
        if (r >= 0 && c >= 0 && r < cells_ && c < cells_) height_[idx(r, c)] = static_cast<float>(b.height);
      }
    }
  }
  void add_unseen_box(const Box& b) {
    for (int r = cell(b.y0); r < cell(b.y1); ++r) {
      for (int c = cell(b.x0); c < cell(b.x1); ++c) {
        if (r >= 0 && c >= 0 && r < cells_ && c < cells_) unseen_[idx(r, c)] = 1;
      }
    }
  }
  void set_goal(const std::string& category, const Box& b) {
    goal_category_ = category;
    goal_ = b;
    add_box(b);
  }

  double height_at(double x, double y) const {
    const int r = cell(y), c = cell(x);
    if (r < 0 || c < 0 || r >= cells_ || c >= cells_) return 2.5;
    return height_[idx(r, c)];
  }

  // Planar depth in millimetres, 0 beyond the camera's range.
  std::vector<uint16_t> render_depth(const CameraModel& cam, const Pose3& pose) const {
    std::vector<uint16_t> depth(static_cast<size_t>(cam.width) * cam.height, 0);
    for (int u = 0; u < cam.width; ++u) {
      const double left = -(u + 0.5 - cam.cx) / cam.fx;  // per unit of depth
      const double per_depth = std::hypot(1.0, left);      // horizontal range per unit of depth
      const double bearing = pose.yaw + std::atan2(left, 1.0);
      // Cells the column crosses that rise above the floor: (range, height).
      std::vector<std::pair<double, double>> rises;
      const double max_range = cam.max_depth_m * per_depth + 0.1;
      for (double r = 0.02; r < max_range; r += resolution_ / 2) {
        const double h = height_at(pose.x + r * std::cos(bearing), pose.y + r * std::sin(bearing));
        if (h > 0) rises.emplace_back(r, h);
        if (h >= 2.5) break;
      }
      for (int v = 0; v < cam.height; ++v) {
        const double up = -(v + 0.5 - cam.cy) / cam.fy;  // per unit of depth
        double t = INFINITY;
        for (const auto& [r, h] : rises) {
          const double td = r / per_depth;
          const double z = cam.height_m + up * td;
          if (z <= h && z >= 0) {
            t = td;
            break;
          }
          if (up < 0 && z < 0) break;  // the floor comes first
        }
        if (up < 0) t = std::min(t, cam.height_m / -up);
        if (t >= cam.min_depth_m && t <= cam.max_depth_m) depth[static_cast<size_t>(v) * cam.width + u] = static_cast<uint16_t>(t * 1000);
      }
    }
    return depth;
  }

  // A box around the goal when its centre is in the field of view and not occluded.
  std::optional<DetectionInput> detect_goal(const CameraModel& cam, const Pose3& pose,
                                            const std::vector<uint16_t>& depth) const {
    if (!goal_) return std::nullopt;
    double u_min = INFINITY, u_max = -INFINITY, dist_min = INFINITY;
    for (double x : {goal_->x0, goal_->x1}) {
      for (double y : {goal_->y0, goal_->y1}) {
        const double dx = x - pose.x, dy = y - pose.y;
        const double forward = dx * std::cos(pose.yaw) + dy * std::sin(pose.yaw);
        const double left = -dx * std::sin(pose.yaw) + dy * std::cos(pose.yaw);
        if (forward <= 0.1) return std::nullopt;
        const double u = cam.cx - cam.fx * left / forward;
        u_min = std::min(u_min, u);
        u_max = std::max(u_max, u);
        dist_min = std::min(dist_min, forward);
      }
    }
    if (dist_min > 4.5) return std::nullopt;
    const int x0 = std::max(0, static_cast<int>(u_min)), x1 = std::min(cam.width, static_cast<int>(u_max) + 1);
    if (x1 - x0 < 2) return std::nullopt;
    const int y0 = static_cast<int>(cam.cy - cam.fy * (goal_->height - cam.height_m) / dist_min);
    const int y1 = static_cast<int>(cam.cy + cam.fy * cam.height_m / dist_min);
    const int yc = std::clamp((std::max(0, y0) + std::min(cam.height, y1)) / 2, 0, cam.height - 1);
    const int xc = (x0 + x1) / 2;
    // Occlusion: the depth at the box centre must be about the object's distance.
    const double seen = depth[static_cast<size_t>(yc) * cam.width + xc] * 0.001;
    if (seen <= 0 || seen < dist_min - 0.3) return std::nullopt;
    DetectionInput d;
    d.category = goal_category_;
    d.score = 0.9f;
    d.box = BoxPx{x0, std::max(0, y0), x1, std::min(cam.height, y1)};
    return d;
  }

  // One step's input as the sim would send it: the depth seen from `pose`, rendered into
  // `depth` (the input only points at it, so it must outlive the input), the goal's box when
  // it is in sight, and an image-text score that is high exactly then.
  StepInput step_input(const CameraModel& cam, const Pose3& pose, long step, uint64_t collisions,
                       std::span<const uint8_t> rgb, std::vector<uint16_t>& depth) const {
    depth = render_depth(cam, pose);
    StepInput in;
    in.step = step;
    in.pose = pose;
    in.collisions = collisions;
    in.camera = cam;
    in.rgb = rgb;
    in.depth_mm = depth;
    if (auto d = detect_goal(cam, pose, depth)) in.detections.push_back(*d);
    in.image_text_score = in.detections.empty() ? 0.3f : 0.9f;
    return in;
  }

  bool goal_within(const Pose3& pose, double distance_m) const {
    if (!goal_) return false;
    const double dx = std::max({goal_->x0 - pose.x, 0.0, pose.x - goal_->x1});
    const double dy = std::max({goal_->y0 - pose.y, 0.0, pose.y - goal_->y1});
    return std::hypot(dx, dy) <= distance_m;
  }

  // Applies one action; a blocked forward move counts a collision and leaves the pose.
  void apply(ActionKind action, Pose3& pose, uint64_t& collisions, double radius_m = 0.18) const {
    constexpr double kTurn = M_PI / 6;
    if (action == ActionKind::TurnLeft) pose.yaw = std::remainder(pose.yaw + kTurn, 2 * M_PI);
    if (action == ActionKind::TurnRight) pose.yaw = std::remainder(pose.yaw - kTurn, 2 * M_PI);
    if (action != ActionKind::MoveForward) return;
    const double nx = pose.x + 0.25 * std::cos(pose.yaw), ny = pose.y + 0.25 * std::sin(pose.yaw);
    for (double a = 0; a < 2 * M_PI; a += M_PI / 8) {
      for (double r : {0.0, radius_m / 2, radius_m}) {
        if (blocked(nx + r * std::cos(a), ny + r * std::sin(a))) {
          ++collisions;
          return;
        }
      }
    }
    pose.x = nx;
    pose.y = ny;
  }

 private:
  bool blocked(double x, double y) const {
    const int r = cell(y), c = cell(x);
    return height_at(x, y) > 0 || (r >= 0 && c >= 0 && r < cells_ && c < cells_ && unseen_[idx(r, c)]);
  }
  int cell(double v) const { return static_cast<int>(std::floor(v / resolution_)); }
  size_t idx(int r, int c) const { return static_cast<size_t>(r) * cells_ + c; }

  double resolution_;
  int cells_;
  std::vector<float> height_;
  std::vector<uint8_t> unseen_;  // blocks motion, invisible to the depth
  std::string goal_category_;
  std::optional<Box> goal_;
};

// Row-major inside flags of a w x h box as mask runs (ObjectDetection.mask_runs): outside, inside,
// ..., starting outside.
inline std::vector<uint32_t> encode_mask(const std::vector<uint8_t>& inside) {
  std::vector<uint32_t> runs{0};
  uint8_t current = 0;
  for (uint8_t v : inside) {
    if ((v != 0) != (current != 0)) {
      runs.push_back(0);
      current = v != 0;
    }
    ++runs.back();
  }
  return runs;
}

inline CameraModel test_camera(int width = 160, int height = 120) {
  CameraModel cam;
  cam.width = width;
  cam.height = height;
  cam.hfov_rad = 79.0 * M_PI / 180.0;
  cam.fx = cam.fy = (width / 2.0) / std::tan(cam.hfov_rad / 2);
  cam.cx = width / 2.0;
  cam.cy = height / 2.0;
  cam.min_depth_m = 0.5;
  cam.max_depth_m = 5.0;
  cam.height_m = 0.88;
  cam.tilt_rad = 0;
  return cam;
}

// A grey RGB frame as JPEG, so keyframes and gate crops have an image to cut.
inline std::vector<uint8_t> grey_jpeg(int width, int height) {
  Image image = make_image(width, height, 3);
  std::fill(image.pixels.begin(), image.pixels.end(), 128);
  return encode_jpeg(image);
}

}  // namespace fsnav::reactive_base::testing
