#include "fsnav/reactive_base/floor_planes.hpp"

#include <algorithm>
#include <cmath>

namespace fsnav::reactive_base {
namespace {

// A forward move shorter than this (blocked, or barely sliding) is no measure of the slope.
constexpr double kMinLevelTravelM = 0.05;

}  // namespace

int FloorPlanes::update(const Pose3& pose, bool moved_forward) {
  level_ = planes_.empty() || level_move(pose, moved_forward);
  if (planes_.empty()) {
    current_ = open_plane(pose.z);
  } else if (level_) {
    const FloorPlane* known = known_plane_near(pose.z);
    current_ = known ? known->label : open_plane(pose.z);
  }
  last_pose_ = pose;
  return current_;
}

double FloorPlanes::height_above_plane(double z) const {
  for (const FloorPlane& p : planes_) {
    if (p.label == current_) return z - p.z;
  }
  return 0;
}

bool FloorPlanes::level_move(const Pose3& pose, bool moved_forward) const {
  if (!moved_forward || !last_pose_) return false;
  const double travel = std::hypot(pose.x - last_pose_->x, pose.y - last_pose_->y);
  return travel >= kMinLevelTravelM && std::abs(pose.z - last_pose_->z) <= config_.level_slope * travel;
}

const FloorPlane* FloorPlanes::known_plane_near(double z) const {
  const FloorPlane* best = nullptr;
  for (const FloorPlane& p : planes_) {
    if (std::abs(p.z - z) <= config_.gap_m && (!best || std::abs(p.z - z) < std::abs(best->z - z))) best = &p;
  }
  return best;
}

int FloorPlanes::open_plane(double z) {
  int label = static_cast<int>(std::lround(z / config_.storey_height_m));
  const auto on = std::find_if(planes_.begin(), planes_.end(), [&](const FloorPlane& p) { return p.label == current_; });
  const int step = on == planes_.end() || z >= on->z ? 1 : -1;
  const auto taken = [&](int l) {
    return std::any_of(planes_.begin(), planes_.end(), [&](const FloorPlane& p) { return p.label == l; });
  };
  while (taken(label)) label += step;
  planes_.push_back(FloorPlane{label, z});
  return label;
}

}  // namespace fsnav::reactive_base
