// The 3-D map's side of the coordinate memory: keyframe depth checked, inserted into the
// OcTree, the occlusion check of recall and the floors' 3-D summaries (docs/memory.md "The
// 3-D map", "Floors in 3-D").
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "fsnav/memory_store/coordinate_memory.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsnav::memory_store {

namespace {

Rejection malformed(std::string detail) { return Rejection{RejectReason::MalformedDepth, "depth: " + std::move(detail)}; }

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

// The median pose z of each floor's keyframes: the base keys floors by the robot's height, and
// the median keeps a keyframe taken on the stairs from moving its floor's plane.
std::map<int, double> floor_planes(const KeyframeStore& store) {
  std::map<int, double> planes;
  for (int floor : store.floors()) {
    std::vector<double> z;
    for (const KeyframeRecord* k : store.on_floor(floor)) z.push_back(k->z);
    if (z.empty()) continue;
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
    planes[floor] = z[z.size() / 2];
  }
  return planes;
}

// The lowest plane above `z`, or +inf.
double plane_above(const std::map<int, double>& planes, double z) {
  double above = std::numeric_limits<double>::infinity();
  for (const auto& [floor, plane] : planes) {
    if (plane > z) above = std::min(above, plane);
  }
  return above;
}

}  // namespace

WriteOutcome CoordinateMemory::validate_depth(const KeyframeDepth& d) const {
  if (d.empty()) return std::nullopt;  // a keyframe without depth does not reach the map
  const Map3dSettings& m = config_.map3d;
  if (d.width <= 0 || d.height <= 0 || d.width > m.max_depth_width || d.height > m.max_depth_height) {
    return malformed(fmt::format("{}x{}: allowed 1x1 to {}x{} (map3d.max_depth_width/height)", d.width, d.height,
                                 m.max_depth_width, m.max_depth_height));
  }
  const size_t expected = static_cast<size_t>(d.width) * static_cast<size_t>(d.height);
  if (d.depth_mm.size() != expected) {
    return malformed(fmt::format("{} values, {}x{} needs {}", d.depth_mm.size(), d.width, d.height, expected));
  }
  if (!finite_positive(d.fx) || !finite_positive(d.fy) || !std::isfinite(d.cx) || !std::isfinite(d.cy)) {
    return malformed(fmt::format("intrinsics fx {} fy {} cx {} cy {}: focal lengths must be positive, all finite",
                                 d.fx, d.fy, d.cx, d.cy));
  }
  if (!std::isfinite(d.camera_height_m) || !std::isfinite(d.tilt_rad) || std::abs(d.tilt_rad) >= M_PI / 2) {
    return malformed(fmt::format("camera height {} m, tilt {} rad: finite, tilt within (-pi/2, pi/2)",
                                 d.camera_height_m, d.tilt_rad));
  }
  // Millimetres as uint16 cannot be NaN or negative; 0 is "no return"; above the bound is broken.
  const double limit_mm = m.max_depth_m * 1000.0;
  for (size_t i = 0; i < d.depth_mm.size(); ++i) {
    if (d.depth_mm[i] > limit_mm) {
      return malformed(fmt::format("depth_mm[{}] = {}: above map3d.max_depth_m = {} m (0 means no return)", i,
                                   d.depth_mm[i], m.max_depth_m));
    }
  }
  return std::nullopt;
}

void CoordinateMemory::insert_depth(KeyframeRecord& k) {
  if (k.depth.empty()) return;
  voxel_map::DepthView view;
  view.camera = voxel_map::Point3{k.pose.x, k.pose.y, k.z + k.depth.camera_height_m};
  view.yaw = k.pose.yaw;
  view.tilt_rad = k.depth.tilt_rad;
  view.width = k.depth.width;
  view.height = k.depth.height;
  view.fx = k.depth.fx;
  view.fy = k.depth.fy;
  view.cx = k.depth.cx;
  view.cy = k.depth.cy;
  view.depth_mm = k.depth.depth_mm;
  map_.insert(view);
  k.depth.depth_mm = {};  // in the map now; the store keeps the camera's geometry only
}

bool CoordinateMemory::sees(const KeyframeRecord& k, double x, double y) const {
  const RetrievalSettings& r = config_.retrieval;
  // A keyframe without depth has no known camera height: its ray runs level at the target's.
  const double camera_height = k.depth.empty() ? r.target_height_m : k.depth.camera_height_m;
  const voxel_map::Point3 camera{k.pose.x, k.pose.y, k.z + camera_height};
  const double target_z = k.z + r.target_height_m;
  if (map_.line_of_sight(camera, voxel_map::Point3{x, y, target_z}, r.occlusion_tolerance_m)) return true;
  // A surface marks its whole voxel, which reaches up to one voxel edge past it. A ray that
  // passes an occluder's edge closer than that meets the voxel, and every ray to a point on the
  // edge of the occluder's shadow does: a frontier is such a point. So the view also counts when
  // it sees the point one voxel edge to either side across the ray; a wall that hides the point
  // hides those too.
  const double across_x = -(y - camera.y), across_y = x - camera.x;
  const double length = std::hypot(across_x, across_y);
  if (length <= 0) return false;
  const double edge = map_.resolution_m();
  for (const double side : {1.0, -1.0}) {
    const voxel_map::Point3 beside{x + side * edge * across_x / length, y + side * edge * across_y / length, target_z};
    if (map_.line_of_sight(camera, beside, r.occlusion_tolerance_m)) return true;
  }
  return false;
}

// Each floor's band of the map runs from its plane to the plane above (the top floor's is open
// upward), both lowered by one voxel so the voxel holding a floor's own surface is that
// floor's, whichever side of a voxel boundary the plane falls on.
void CoordinateMemory::add_3d_view(std::vector<FloorSummary>& floors) const {
  const std::map<int, double> planes = floor_planes(store_);
  const double voxel = map_.resolution_m();
  for (FloorSummary& summary : floors) {
    const auto plane = planes.find(summary.floor);
    if (plane == planes.end()) continue;
    summary.plane_z = plane->second;
    summary.explored_m3 = map_.known_volume_m3(plane->second - voxel, plane_above(planes, plane->second) - voxel);
    for (const auto& o : map_.openings_in_plane(plane->second, config_.map3d.min_stair_opening_m2)) {
      summary.stair_openings.push_back(StairOpening{o.centre.x, o.centre.y, o.area_m2});
    }
  }
}

}  // namespace fsnav::memory_store
