#pragma once
// The 3-D picture of one episode (fsnav-map --3d): a perspective view of memory_store's OcTree
// (the episode log's map3d.bt) for reports. Occupied voxels are drawn as shaded cubes coloured
// by height (blue low, red high over the map's height range), far ones first; each floor's
// ceiling is cut away (voxels more than `ceiling_cut_m` above the floor they stand on) so the
// rooms show from above; the trajectory is a line at the robot's height with its start (green)
// and end (red). The floors are the trajectory's: each floor index at the median height of its
// poses. OpenCV stays in render3d.cpp.
#include <string>
#include <vector>

#include "fsnav/common/expected.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/episode_log/episode_log.hpp"
#include "fsnav/voxel_map/voxel_map.hpp"

namespace fsnav::map {

struct Render3dOptions {
  int width = 1200;
  int height = 900;
  double azimuth_deg = -120;  // where the viewer stands, counter-clockwise from +x around the map's centre
  double elevation_deg = 40;  // how far above the horizon
  double ceiling_cut_m = 2.0;
  std::string title;
};

// Floors as the trajectory knows them: (floor index, height), lowest first.
std::vector<std::pair<int, double>> floor_heights(const std::vector<episode_log::LoggedPose>& trajectory);

// The error names what is missing (a map without an occupied voxel below the cut).
Expected<Image, std::string> render_map3d(const voxel_map::VoxelMap& map,
                                          const std::vector<episode_log::LoggedPose>& trajectory,
                                          const Render3dOptions& options);

}  // namespace fsnav::map
