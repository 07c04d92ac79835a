#pragma once
// A depth view of a flat wall square to the optical axis (planar depth is the same at every
// pixel), shared by the voxel_map and memory tests and bench_memory.
#include <cmath>
#include <cstdint>
#include <vector>

#include "fsnav/voxel_map/voxel_map.hpp"

namespace fsnav::testing {

struct WallDepth {
  int width = 80;
  int height = 60;
  double hfov_rad = 79.0 * M_PI / 180.0;
  double fx() const { return (width / 2.0) / std::tan(hfov_rad / 2); }
  double cx() const { return width / 2.0; }
  double cy() const { return height / 2.0; }
  // Every pixel `distance_m` away (0: no return anywhere, which inserts nothing).
  std::vector<uint16_t> at(double distance_m) const {
    return std::vector<uint16_t>(static_cast<size_t>(width) * height, static_cast<uint16_t>(std::lround(distance_m * 1000)));
  }
  // The view of `depth` (kept alive by the caller) from a level camera at `camera` facing +x.
  voxel_map::DepthView view(const voxel_map::Point3& camera, const std::vector<uint16_t>& depth) const {
    voxel_map::DepthView v;
    v.camera = camera;
    v.width = width;
    v.height = height;
    v.fx = v.fy = fx();
    v.cx = cx();
    v.cy = cy();
    v.depth_mm = depth;
    return v;
  }
};

}  // namespace fsnav::testing
