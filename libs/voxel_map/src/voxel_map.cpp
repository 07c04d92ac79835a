// VoxelMap over OctoMap's OcTree: the one translation unit that includes OctoMap.
#include "fsnav/voxel_map/voxel_map.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "fsnav/voxel_map/bt_check.hpp"

namespace fsnav::voxel_map {

struct VoxelMap::Tree {
  explicit Tree(double resolution) : octree(resolution) {}
  octomap::OcTree octree;
};

namespace {

octomap::point3d point(const Point3& p) {
  return octomap::point3d(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
}

// The camera's orientation, its sines and cosines taken once per view, not once per pixel.
struct CameraBasis {
  explicit CameraBasis(const DepthView& view)
      : cos_tilt(std::cos(view.tilt_rad)), sin_tilt(std::sin(view.tilt_rad)),
        cos_yaw(std::cos(view.yaw)), sin_yaw(std::sin(view.yaw)) {}
  double cos_tilt, sin_tilt, cos_yaw, sin_yaw;
};

// The world direction of pixel (u, v) scaled to planar depth 1 (camera z = 1).
Point3 pixel_ray(const DepthView& view, const CameraBasis& b, double u, double v) {
  const double cam_x = (u - view.cx) / view.fx, cam_y = (v - view.cy) / view.fy;
  const double forward = b.cos_tilt + cam_y * b.sin_tilt, up = b.sin_tilt - cam_y * b.cos_tilt, left = -cam_x;
  return {forward * b.cos_yaw - left * b.sin_yaw, forward * b.sin_yaw + left * b.cos_yaw, up};
}

}  // namespace

VoxelMap::VoxelMap(MapSettings settings) : tree_(std::make_unique<Tree>(settings.resolution_m)), settings_(settings) {}
VoxelMap::VoxelMap(std::unique_ptr<Tree> tree, MapSettings settings) : tree_(std::move(tree)), settings_(settings) {}
VoxelMap::~VoxelMap() = default;
VoxelMap::VoxelMap(VoxelMap&&) noexcept = default;
VoxelMap& VoxelMap::operator=(VoxelMap&&) noexcept = default;

void VoxelMap::insert(const DepthView& view) {
  octomap::Pointcloud cloud;
  cloud.reserve(view.depth_mm.size());
  const Point3& o = view.camera;
  const CameraBasis basis(view);
  for (int v = 0; v < view.height; ++v) {
    for (int u = 0; u < view.width; ++u) {
      const uint16_t mm = view.depth_mm[static_cast<size_t>(v) * view.width + u];
      // 0 is "no information", not "free to the range": the sim's renderer, like an RGB-D
      // camera, writes 0 both beyond its far limit and below its near limit (0.5 m). A free ray
      // for the near case would carve through the wall the camera stands at and free the
      // voxels behind it, so a zero pixel inserts nothing.
      if (mm == 0) continue;
      const Point3 ray = pixel_ray(view, basis, u, v);
      const double planar = mm * 0.001;
      cloud.push_back(static_cast<float>(o.x + ray.x * planar), static_cast<float>(o.y + ray.y * planar),
                      static_cast<float>(o.z + ray.z * planar));
    }
  }
  // discretize: one ray per end voxel (the 80×60 rays of a keyframe share end voxels at 10 cm).
  tree_->octree.insertPointCloud(cloud, point(o), settings_.max_range_m, /*lazy_eval=*/false, /*discretize=*/true);
}

bool VoxelMap::line_of_sight(const Point3& from, const Point3& to, double end_tolerance_m) const {
  const Point3 d{to.x - from.x, to.y - from.y, to.z - from.z};
  const double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (length <= end_tolerance_m) return true;
  octomap::point3d end;
  // ignoreUnknownCells: unknown space does not block; maxRange stops short of the target's surface.
  return !tree_->octree.castRay(point(from), point(d), end, /*ignoreUnknownCells=*/true, length - end_tolerance_m);
}

double VoxelMap::known_volume_m3(double z_min, double z_max) const {
  double volume = 0;
  for (auto it = tree_->octree.begin_leafs(), end = tree_->octree.end_leafs(); it != end; ++it) {
    const double z = it.getZ();
    if (z < z_min || z >= z_max) continue;
    const double size = it.getSize();
    volume += size * size * size;
  }
  return volume;
}

std::vector<Voxel> VoxelMap::occupied_voxels() const {
  std::vector<Voxel> out;
  for (auto it = tree_->octree.begin_leafs(), end = tree_->octree.end_leafs(); it != end; ++it) {
    if (tree_->octree.isNodeOccupied(*it)) out.push_back(Voxel{{it.getX(), it.getY(), it.getZ()}, it.getSize()});
  }
  return out;
}

namespace {

using ColumnKey = std::pair<octomap::key_type, octomap::key_type>;

// Flood fill of 8-connected columns from `seed`, removing them from `open`.
std::vector<ColumnKey> take_patch(std::set<ColumnKey>& open, ColumnKey seed) {
  std::vector<ColumnKey> patch{seed}, todo{seed};
  open.erase(seed);
  while (!todo.empty()) {
    const ColumnKey c = todo.back();
    todo.pop_back();
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const ColumnKey n{static_cast<octomap::key_type>(c.first + dx), static_cast<octomap::key_type>(c.second + dy)};
        if (open.erase(n) == 0) continue;
        patch.push_back(n);
        todo.push_back(n);
      }
    }
  }
  return patch;
}

}  // namespace

std::vector<PlaneOpening> VoxelMap::openings_in_plane(double plane_z, double min_area_m2) const {
  const octomap::OcTree& t = tree_->octree;
  if (t.size() == 0) return {};
  const double res = t.getResolution();
  double x0, y0, z0, x1, y1, z1;
  t.getMetricMin(x0, y0, z0);
  t.getMetricMax(x1, y1, z1);
  const octomap::key_type layers[] = {t.coordToKey(plane_z - 1.5 * res), t.coordToKey(plane_z - 0.5 * res),
                                      t.coordToKey(plane_z + 0.5 * res)};
  std::set<ColumnKey> open;
  for (octomap::key_type kx = t.coordToKey(x0), kx_end = t.coordToKey(x1); kx <= kx_end; ++kx) {
    for (octomap::key_type ky = t.coordToKey(y0), ky_end = t.coordToKey(y1); ky <= ky_end; ++ky) {
      bool free_through = true;
      for (octomap::key_type kz : layers) {
        const octomap::OcTreeNode* node = t.search(octomap::OcTreeKey(kx, ky, kz));
        free_through = free_through && node && !t.isNodeOccupied(node);
      }
      if (free_through) open.insert({kx, ky});
    }
  }
  std::vector<PlaneOpening> out;
  while (!open.empty()) {
    const std::vector<ColumnKey> patch = take_patch(open, *open.begin());
    PlaneOpening o;
    o.area_m2 = static_cast<double>(patch.size()) * res * res;
    if (o.area_m2 < min_area_m2) continue;
    for (const ColumnKey& c : patch) {
      o.centre.x += t.keyToCoord(c.first) / static_cast<double>(patch.size());
      o.centre.y += t.keyToCoord(c.second) / static_cast<double>(patch.size());
    }
    o.centre.z = plane_z;
    out.push_back(o);
  }
  return out;
}

double VoxelMap::resolution_m() const { return tree_->octree.getResolution(); }
size_t VoxelMap::node_count() const { return tree_->octree.size(); }
size_t VoxelMap::approximate_bytes() const { return tree_->octree.memoryUsage(); }
void VoxelMap::clear() { tree_->octree.clear(); }

std::string VoxelMap::to_bt() const {
  std::ostringstream out;
  tree_->octree.writeBinaryConst(out);
  return out.str();
}

Expected<VoxelMap, std::string> VoxelMap::from_bt(std::string_view bytes) {
  const auto header = check_bt(bytes);
  if (!header) return unexpected(header.error());
  auto tree = std::make_unique<Tree>(header->resolution_m);
  std::istringstream in{std::string(bytes)};
  if (!tree->octree.readBinary(in)) return unexpected(std::string("OctoMap could not read the checked file"));
  MapSettings settings;
  settings.resolution_m = header->resolution_m;
  return VoxelMap(std::move(tree), settings);
}

}  // namespace fsnav::voxel_map
