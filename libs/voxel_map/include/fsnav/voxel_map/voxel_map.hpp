#pragma once
// A 3-D occupancy map of one episode: an OctoMap OcTree (probabilistic voxels, free / occupied
// / unknown) filled by ray-cast insertion of depth images, asked whether a line of sight is
// clear, and saved as OctoMap's own binary format (.bt). The OcTree is hidden behind this
// interface so only src/voxel_map.cpp compiles OctoMap's headers.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fsnav/common/expected.hpp"

namespace fsnav::voxel_map {

struct Point3 {
  double x = 0;
  double y = 0;
  double z = 0;
};

// A planar depth image and the pinhole camera that took it, in the world frame: camera frame x
// right, y down, z forward; `tilt_rad` rotates it about x (positive looks up), `yaw` about the
// world's z (counter-clockwise from +x).
struct DepthView {
  Point3 camera;  // optical centre
  double yaw = 0;
  double tilt_rad = 0;
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::span<const uint16_t> depth_mm;  // row-major, width·height values, 0 = no return (too near or too far)
};

struct MapSettings {
  double resolution_m = 0.1;  // voxel edge
  double max_range_m = 5.0;   // a ray is inserted up to here; a longer one marks free space only
};

// An occupied voxel (for drawing): its centre and edge.
struct Voxel {
  Point3 centre;
  double size_m = 0;
};

// A hole in a horizontal plane (a stairwell seen in a floor): a connected patch of columns
// where the map is known free through the plane (docs/memory.md "Floors in 3-D").
struct PlaneOpening {
  Point3 centre;  // mean of its columns' centres, z = the plane
  double area_m2 = 0;
};

class VoxelMap {
 public:
  explicit VoxelMap(MapSettings settings);
  ~VoxelMap();
  VoxelMap(VoxelMap&&) noexcept;
  VoxelMap& operator=(VoxelMap&&) noexcept;

  // Ray-cast insertion of every pixel from the camera (OcTree::insertPointCloud with the
  // camera as origin and max_range_m): the voxels a ray crosses become more likely free, the
  // voxel it ends in more likely occupied; a ray longer than max_range_m marks free space only.
  // A pixel of 0 (no return: too far or too near, the camera cannot tell which) inserts nothing.
  // The caller checked the view (size, finite intrinsics).
  void insert(const DepthView& view);

  // True when the segment from `from` to `to` crosses no occupied voxel before its last
  // `end_tolerance_m` (free and unknown voxels let it through; the end is the target's own
  // surface). A segment no longer than the tolerance is clear.
  bool line_of_sight(const Point3& from, const Point3& to, double end_tolerance_m) const;

  // Known (free or occupied) leaf volume whose voxel centres lie in [z_min, z_max), m³.
  double known_volume_m3(double z_min, double z_max) const;
  std::vector<Voxel> occupied_voxels() const;
  // The openings of the plane z = plane_z: 8-connected patches of voxel columns whose three
  // voxels nearest the plane (centres within 1.5 voxels below to 0.5 above it, so they cover
  // the plane wherever it falls in a voxel) are all known free: free space a camera saw through
  // the plane. A floor is occupied there and the space under it unseen, so it never counts.
  // Patches smaller than min_area_m2 are dropped; in order of their first column (x, then y).
  std::vector<PlaneOpening> openings_in_plane(double plane_z, double min_area_m2) const;

  double resolution_m() const;
  size_t node_count() const;
  size_t approximate_bytes() const;
  void clear();

  // OctoMap's binary format (.bt: maximum-likelihood free/occupied), readable by octovis and
  // octomap-tools.
  std::string to_bt() const;
  // A .bt file's content; an error names what is wrong (bt_check.hpp) and loses nothing.
  static Expected<VoxelMap, std::string> from_bt(std::string_view bytes);

 private:
  struct Tree;
  explicit VoxelMap(std::unique_ptr<Tree> tree, MapSettings settings);
  std::unique_ptr<Tree> tree_;
  MapSettings settings_;
};

}  // namespace fsnav::voxel_map
